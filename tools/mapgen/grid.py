"""Occupancy grid shared by the generators: a bytearray, row-major, 1 = rock, 0 = free.

Free space is judged as the planners move: 8-connected with no corner cutting (a diagonal
step only when both orthogonal neighbours are free). Two cells joined that way are always
joined through an orthogonal neighbour too, so the free components are exactly the
4-connected components, which is what `free_components` computes.
"""

ROCK = 1
FREE = 0


class Grid:
    """A width x height occupancy grid; cells off the map count as rock."""

    def __init__(self, width, height, fill=ROCK):
        self.width = width
        self.height = height
        self.cells = bytearray([fill]) * (width * height)

    def get(self, x, y):
        """1 when (x, y) is rock or off the map."""
        if 0 <= x < self.width and 0 <= y < self.height:
            return self.cells[y * self.width + x]
        return ROCK

    def set(self, x, y, value):
        """Sets an on-map cell; off-map writes are ignored."""
        if 0 <= x < self.width and 0 <= y < self.height:
            self.cells[y * self.width + x] = value

    def rock_fraction(self):
        """Fraction of cells that are rock."""
        return self.cells.count(ROCK) / len(self.cells)

    def free_count(self):
        """Number of free cells."""
        return self.cells.count(FREE)

    def fill_disc(self, cx, cy, radius, value):
        """Sets every cell whose centre lies within `radius` of (cx, cy)."""
        r2 = radius * radius
        for y in range(int(cy - radius) - 1, int(cy + radius) + 2):
            dy = y + 0.5 - cy
            for x in range(int(cx - radius) - 1, int(cx + radius) + 2):
                dx = x + 0.5 - cx
                if dx * dx + dy * dy <= r2:
                    self.set(x, y, value)

    def fill_capsule(self, ax, ay, bx, by, radius, value):
        """Sets every cell whose centre lies within `radius` of the segment a-b."""
        vx, vy = bx - ax, by - ay
        length2 = vx * vx + vy * vy
        r2 = radius * radius
        x0, x1 = int(min(ax, bx) - radius) - 1, int(max(ax, bx) + radius) + 2
        y0, y1 = int(min(ay, by) - radius) - 1, int(max(ay, by) + radius) + 2
        for y in range(y0, y1):
            py = y + 0.5 - ay
            for x in range(x0, x1):
                px = x + 0.5 - ax
                t = 0.0 if length2 == 0 else max(0.0, min(1.0, (px * vx + py * vy) / length2))
                dx, dy = px - t * vx, py - t * vy
                if dx * dx + dy * dy <= r2:
                    self.set(x, y, value)

    def add_frame(self, thickness):
        """Turns the outer `thickness` rings of cells to rock so agents cannot leave the map."""
        w, h = self.width, self.height
        for y in range(h):
            for x in range(w):
                if x < thickness or y < thickness or x >= w - thickness or y >= h - thickness:
                    self.cells[y * w + x] = ROCK


def components(grid, value):
    """Labels 4-connected components of cells equal to `value`.

    Returns (labels, sizes): labels[i] is the component of cell i or -1, sizes[k] its size.
    """
    w, h, cells = grid.width, grid.height, grid.cells
    labels = [-1] * (w * h)
    sizes = []
    for seed in range(w * h):
        if cells[seed] != value or labels[seed] >= 0:
            continue
        label = len(sizes)
        labels[seed] = label
        stack, size = [seed], 0
        while stack:
            i = stack.pop()
            size += 1
            x = i % w
            for n, ok in ((i - 1, x > 0), (i + 1, x < w - 1), (i - w, i >= w), (i + w, i < w * (h - 1))):
                if ok and cells[n] == value and labels[n] < 0:
                    labels[n] = label
                    stack.append(n)
        sizes.append(size)
    return labels, sizes


def free_components(grid):
    """Free components under 8-connectivity without corner cutting (= 4-connectivity)."""
    return components(grid, FREE)


def keep_largest_free_component(grid):
    """Fills every free component but the largest (the lowest label on a tie) with rock."""
    labels, sizes = free_components(grid)
    if not sizes:
        return
    keep = max(range(len(sizes)), key=lambda k: (sizes[k], -k))
    for i, label in enumerate(labels):
        if label >= 0 and label != keep:
            grid.cells[i] = ROCK


def neighbour_counts(grid):
    """Rock count over each cell's 3x3 block (itself included; off-map counts as rock)."""
    w, h, cells = grid.width, grid.height, grid.cells
    padded_rows = [[1] + list(cells[y * w:(y + 1) * w]) + [1] for y in range(h)]
    row_sums = [[r[x] + r[x + 1] + r[x + 2] for x in range(w)] for r in padded_rows]
    rock_row = [3] * w
    sums = [rock_row] + row_sums + [rock_row]
    out = []
    for y in range(h):
        a, b, c = sums[y], sums[y + 1], sums[y + 2]
        out.extend(a[x] + b[x] + c[x] for x in range(w))
    return out


def smooth(grid, birth, survive):
    """One cellular-automaton step: a free cell turns rock with >= `birth` rock in its 3x3
    block, a rock cell stays rock with >= `survive`."""
    counts = neighbour_counts(grid)
    cells = grid.cells
    for i, n in enumerate(counts):
        cells[i] = 1 if n >= (survive if cells[i] else birth) else 0


def upscale(grid, factor):
    """A grid `factor` times larger in each direction, each cell copied into a block."""
    out = Grid(grid.width * factor, grid.height * factor)
    w = grid.width
    for y in range(out.height):
        src = grid.cells[(y // factor) * w:(y // factor + 1) * w]
        row = bytearray()
        for v in src:
            row.extend(bytes([v]) * factor)
        out.cells[y * out.width:(y + 1) * out.width] = row
    return out


def add_frame_and_connect(grid, thickness=2):
    """Frames the map in rock, then keeps only the largest free component."""
    grid.add_frame(thickness)
    keep_largest_free_component(grid)
