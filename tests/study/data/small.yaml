# A small static scenario on a 48x32 map with two walls (adapted from tests/app/data/small.yaml):
# a run takes a few milliseconds, so studies of it are fast enough for tests.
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
