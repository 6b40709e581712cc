map: {image: split.png}
agents: [[2, 2]]
tasks:
  points: [[30, 10]]
  allow_unreachable: true
