# A small dynamic scenario: arrivals, abort at step 150.
name: small-dynamic
seed: 3
runs: 2
map: {image: rooms.png, agent_radius: 0.4}
agents:
  - [3.5, 3.5]
  - [44.5, 28.5]
tasks:
  initial: 0
  arrival: {probability: 0.2, max_open: 8}
mission: {max_steps: 150}
auction:
  method: nearest
  solver: cbc
render: {snapshots: [0, 50], scale: 2}
