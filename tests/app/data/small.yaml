# A small static scenario on a 48x32 map with two walls: fast enough for CLI tests.
name: small
seed: 7
runs: 4
map: {image: rooms.png, agent_radius: 0.4}
agents:
  - [3.5, 3.5]
  - [44.5, 28.5]
tasks:
  initial: 12
mission: {}
auction:
  method: selective
  depth: 3
  bundles: 100
  solver: exact
