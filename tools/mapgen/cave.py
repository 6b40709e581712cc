"""Map B, cave-like: large non-convex rock masses, narrow passages and dead ends.

A cellular automaton (each cell takes the majority of its 3x3 block) grows caves on a
coarse grid a quarter of the size, so that features are large; the result is upscaled
twice, and at each scale the rock boundary is roughened with noise and smoothed again,
which gives organic walls instead of blocks. Chambers cut off from the main cave are joined
to it by narrow passages dug along the shortest way through rock; smaller pockets are filled.
"""

from .grid import FREE, ROCK, Grid, add_frame_and_connect, free_components, smooth, upscale

# Rock probability of the coarse seed grid; its majority rule settles near this fraction.
SEED_ROCK = 0.49
# Cut-off chambers of at least this many cells get a passage; smaller ones are filled.
MIN_CHAMBER = 150
# Radius range of a dug passage in px (a squeeze 3 to 4 px wide), its waypoint spacing and
# the sideways wander of each waypoint, in px.
PASSAGE_RADIUS = (1.5, 2.0)
WAYPOINT = 8
WANDER = 3.0
# Band of rock fractions accepted; a draw outside it is replaced by the next draw.
BAND = (0.40, 0.50)
# The 8 neighbour steps, so dug passages run diagonally as well as straight.
STEPS = ((-1, 0), (1, 0), (0, -1), (0, 1), (-1, -1), (1, -1), (-1, 1), (1, 1))


def _roughen(grid, rng, probability):
    """Flips cells that touch the rock boundary with the given probability."""
    w, h, cells = grid.width, grid.height, grid.cells
    flips = []
    for y in range(1, h - 1):
        for x in range(1, w - 1):
            i = y * w + x
            v = cells[i]
            if (cells[i - 1] != v or cells[i + 1] != v or cells[i - w] != v or cells[i + w] != v) \
                    and rng.random() < probability:
                flips.append(i)
    for i in flips:
        cells[i] ^= 1


def _dig_winding(grid, rng, path):
    """Digs along `path` (cell centres, end to end), its inner waypoints every WAYPOINT px
    pushed sideways by up to WANDER px so that the passage winds like a natural squeeze."""
    points = [path[0]]
    for k in range(WAYPOINT, len(path) - WAYPOINT // 2, WAYPOINT):
        x, y = path[k]
        points.append((x + rng.uniform(-WANDER, WANDER), y + rng.uniform(-WANDER, WANDER)))
    points.append(path[-1])
    for (ax, ay), (bx, by) in zip(points, points[1:]):
        grid.fill_capsule(ax, ay, bx, by, rng.uniform(*PASSAGE_RADIUS), FREE)


def _nearest_chamber(grid, labels, main):
    """Breadth-first search through rock from the main chamber, 8-connected, away from the
    frame. Returns the first cell of another chamber reached and every cell's parent (-1 for
    cells of the main chamber), or (-1, parents) when no other chamber is reachable."""
    w, h = grid.width, grid.height
    parent = [-2] * (w * h)
    frontier = [i for i, label in enumerate(labels) if label == main]
    for i in frontier:
        parent[i] = -1
    while frontier:
        nxt = []
        for i in frontier:
            x, y = i % w, i // w
            for dx, dy in STEPS:
                nx, ny = x + dx, y + dy
                n = ny * w + nx
                if not (3 <= nx < w - 3 and 3 <= ny < h - 3) or parent[n] != -2:
                    continue
                parent[n] = i
                if labels[n] >= 0:
                    return n, parent
                nxt.append(n)
        frontier = nxt
    return -1, parent


def _dig_to_nearest(grid, rng, labels, main):
    """Digs a passage from the main chamber to the nearest other one; False when none."""
    reached, parent = _nearest_chamber(grid, labels, main)
    if reached < 0:
        return False
    path, n = [], reached
    while n >= 0:
        path.append((n % grid.width + 0.5, n // grid.width + 0.5))
        n = parent[n]
    _dig_winding(grid, rng, path)
    return True


def _join_chambers(grid, rng):
    """Fills pockets below MIN_CHAMBER, then digs passages until one chamber remains."""
    labels, sizes = free_components(grid)
    for i, label in enumerate(labels):
        if label >= 0 and sizes[label] < MIN_CHAMBER:
            grid.cells[i] = ROCK
    while True:
        labels, sizes = free_components(grid)
        if len(sizes) <= 1:
            return
        main = max(range(len(sizes)), key=lambda k: (sizes[k], -k))
        if not _dig_to_nearest(grid, rng, labels, main):
            return


def _draw(rng, width, height):
    """One cave: coarse automaton, two roughen-and-smooth upscalings, frame and passages."""
    coarse = Grid(width // 4, height // 4)
    coarse.cells = bytearray(ROCK if rng.random() < SEED_ROCK else 0 for _ in coarse.cells)
    for _ in range(5):
        smooth(coarse, 5, 5)
    grid = coarse
    for _ in range(2):
        grid = upscale(grid, 2)
        _roughen(grid, rng, 0.35)
        for _ in range(3):
            smooth(grid, 5, 5)
    grid.add_frame(2)
    _join_chambers(grid, rng)
    add_frame_and_connect(grid)
    return grid


def generate(rng, width=320, height=320):
    """Draws caves until one has a rock fraction inside BAND (width, height multiples of 4)."""
    while True:
        grid = _draw(rng, width, height)
        if BAND[0] <= grid.rock_fraction() <= BAND[1]:
            return grid
