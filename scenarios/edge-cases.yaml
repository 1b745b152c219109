# The default edge-case suite: the situations that break greedy and memoryless
# navigators, a few of each, on the paper's 16x16 and 32x32 grids. Generate with
#   assure scenarios generate --suite scenarios/edge-cases.yaml --out reports/edge-cases.json
# and check its coverage with
#   assure scenarios coverage reports/edge-cases.json --suite scenarios/edge-cases.yaml
name: edge-cases
description: Edge-case families for the drone navigator (issue 5).
seed: 2026
sizes: [16, 32]
families:
  - family: cul-de-sac
    count: 3
    params: {depth: [3, 6], width: [3, 5], shape: [U, C]}
  - family: cul-de-sac
    count: 3
    params: {depth: 6, width: 5, variant: nested}
  - family: cul-de-sac
    count: 3
    params: {depth: 4, width: 3, variant: double}
  - family: corridor
    count: 3
    params: {shape: [straight, zigzag, detour], thickness: 7}
  - family: corridor
    count: 3
    sizes: [32]
    params: {shape: zigzag, thickness: 12, turns: 6, reach: 10}
  - family: wall-gap
    count: 4
    params: {offset: [3, 6], gap: [1, 2]}
  - family: dense-clutter
    count: 5
    params: {density: [0.2, 0.3, 0.4]}
  - family: maze
    count: 4
    params: {loops: [0, 10]}
  - family: spiral
    count: 3
    params: {rings: [2, 3], outward: [false, true]}
  - family: pocket
    count: 3
    params: {inside: [goal, start], facing: [away, side, toward]}
  - family: open-field
    count: 6
    params: {density: [0.0, 0.03]}
  - family: unsolvable
    count: 4
    params: {how: [room, wall], sealed: [goal, start]}
coverage:
  - {feature: family}
  - {feature: grid_size, values: [16, 32]}
  - {feature: density, edges: [0, 0.05, 0.2, 0.4, 1]}
  - {feature: detour_ratio, edges: [1, 1.2, 2, .inf]}
  - {feature: bottlenecks, edges: [0, 1, 5, .inf]}
  - {feature: corridor_cells, edges: [0, 1, 20, .inf]}
  - {feature: greedy_reaches_goal, values: [true, false]}
  - {feature: solvable, values: [true, false]}
  - {feature: goal_octant, values: [E, NE, N, NW, W, SW, S, SE]}
  - {cross: [family, grid_size]}
