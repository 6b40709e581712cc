name: fuzz-full
seed: 42
runs: 3
map: {image: map.png, agent_radius: 0.4, agent_collisions: false}
agents:
  - [2, 2]
  - [28.5, 20.5]
tasks:
  initial: 5
  points: [[20, 3], [5, 20]]
  arrival: {probability: 0.1, max_open: 50}
  placement: wall
  allow_unreachable: false
mission: {max_steps: 600}
auction:
  period: 5
  method: selective
  reward: 300
  alpha: 0.7
  widths: [6, 5, 4, 3, 3, 3, 2, 1, 1]
  depth: 9
  bundles: 1500
  nearest: 6
  beta: 0.5
  gamma: 0.005
  solver: cbc
  planner: field
  idle: work
render: {snapshots: [0, 100], video: false, scale: 2, every: 1, fps: 30, step_counter: true}
