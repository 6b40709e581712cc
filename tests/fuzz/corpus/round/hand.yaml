tasks: [{id: 1}, {id: 2}]
agents:
  - id: 0
  - {id: 5}
bids:
  - {agent: 0, tasks: [1, 2], utility: 3}
  - agent: 5
    tasks: [2]
    utility: ~
