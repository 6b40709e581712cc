"""Map C, a tunnel network: corridors 5-8 px wide dug in solid rock.

Junctions sit on a jittered lattice (PITCH px apart). A growing-tree maze (mostly extending
the newest junction, sometimes an older one) joins COVER of them into a tree, which gives
long winding tunnels with side branches that end blind and leaves solid rock elsewhere; a
few extra links add loops. Each tunnel keeps its width, drifting by a pixel at a time, and
bends at the middle of each leg. An entrance hall on the left edge opens into the network.
Because the tree forces long detours, the travel distance between two points is usually
several times the straight line.
"""

import math

from .grid import FREE, Grid, add_frame_and_connect

# Distance between lattice junctions, their random offset and the bend of a leg, in px.
PITCH = 26
JITTER = 4.0
BEND = 4.0
# Corridor width range in px (a corridor is the set of cells within width/2 of its axis).
WIDTH = (5, 8)
# Fraction of the junctions that the network reaches.
COVER = 0.85
# Probability that the growing tree extends its newest junction (else a random older one).
NEWEST = 0.95
# Probability of keeping the current direction when extending, for longer straight runs.
STRAIGHT = 0.6
# Extra links between reached junctions that are lattice neighbours, which close loops.
LOOPS = 2
# Entrance hall on the left edge: depth and height in px.
HALL = (18, 26)
DIRECTIONS = ((0, 1), (1, 0), (0, -1), (-1, 0))


def _lattice(rng, width, height):
    """Jittered junction positions, indexed [row][column]."""
    cols, rows = (width - PITCH // 2) // PITCH, (height - PITCH // 2) // PITCH
    x0 = (width - (cols - 1) * PITCH) / 2.0
    y0 = (height - (rows - 1) * PITCH) / 2.0
    return [[(x0 + c * PITCH + rng.uniform(-JITTER, JITTER), y0 + r * PITCH + rng.uniform(-JITTER, JITTER))
             for c in range(cols)] for r in range(rows)]


def _next_width(rng, width):
    """The width of the next leg of a tunnel: the same, or one pixel more or less."""
    return min(WIDTH[1], max(WIDTH[0], width + rng.choice((-1, 0, 0, 1))))


def _grow_tree(rng, rows, cols, start):
    """Legs ((r, c), (r2, c2), width) of a growing tree over COVER of the lattice."""
    visited = {start}
    active = [(start, None, rng.randint(*WIDTH))]
    legs = []
    goal = int(COVER * rows * cols)
    while active and len(visited) < goal:
        k = len(active) - 1 if rng.random() < NEWEST else rng.randrange(len(active))
        (r, c), heading, width = active[k]
        options = [(dr, dc) for dr, dc in DIRECTIONS
                   if 0 <= r + dr < rows and 0 <= c + dc < cols and (r + dr, c + dc) not in visited]
        if not options:
            active.pop(k)
            continue
        step = heading if heading in options and rng.random() < STRAIGHT else rng.choice(options)
        nxt = (r + step[0], c + step[1])
        width = _next_width(rng, width)
        visited.add(nxt)
        legs.append(((r, c), nxt, width))
        active.append((nxt, step, width))
    return legs, sorted(visited)


def _loop_legs(rng, visited, legs):
    """LOOPS links between reached lattice neighbours that are not legs yet."""
    present = {frozenset((a, b)) for a, b, _ in legs}
    reached = set(visited)
    extra = []
    for _ in range(1000):
        if len(extra) == LOOPS:
            break
        r, c = rng.choice(visited)
        dr, dc = rng.choice(DIRECTIONS)
        pair = frozenset(((r, c), (r + dr, c + dc)))
        if (r + dr, c + dc) in reached and pair not in present:
            present.add(pair)
            extra.append(((r, c), (r + dr, c + dc), rng.randint(*WIDTH)))
    return extra


def _dig_leg(grid, rng, a, b, width):
    """Digs a corridor from a to b that bends at a point pushed sideways up to BEND px."""
    (ax, ay), (bx, by) = a, b
    length = math.hypot(bx - ax, by - ay) or 1.0
    push = rng.uniform(-BEND, BEND)
    mx, my = (ax + bx) / 2.0 - push * (by - ay) / length, (ay + by) / 2.0 + push * (bx - ax) / length
    grid.fill_capsule(ax, ay, mx, my, width / 2.0, FREE)
    grid.fill_capsule(mx, my, bx, by, width / 2.0, FREE)


def generate(rng, width=480, height=320):
    """Digs the network into solid rock, adds the entrance hall, frames and connects it."""
    grid = Grid(width, height)
    nodes = _lattice(rng, width, height)
    entry = (len(nodes) // 2, 0)
    legs, visited = _grow_tree(rng, len(nodes), len(nodes[0]), entry)
    for (r, c), (r2, c2), w in legs + _loop_legs(rng, visited, legs):
        _dig_leg(grid, rng, nodes[r][c], nodes[r2][c2], w)
    ex, ey = nodes[entry[0]][entry[1]]
    for y in range(int(ey) - HALL[1] // 2, int(ey) + HALL[1] // 2):
        for x in range(2, max(int(ex) + 2, 2 + HALL[0])):
            grid.set(x, y, FREE)
    add_frame_and_connect(grid)
    return grid
