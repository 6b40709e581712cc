# 2 worlds x 2 methods x 2 runs of the small scenario, for the study's tasks.csv: a static
# world that runs to completion, and one with arriving tasks that expire, up to step 150.
name: tasks
runs: 2
scenario: small.yaml
axes:
  world:
    static: {}
    deadlines:
      set: ["tasks.deadline={min: 20, max: 40}", "tasks.arrival={probability: 0.2, max_open: 20}", mission.max_steps=150]
  variant:
    nearest: {set: [auction.method=nearest]}
    d3: {set: [auction.depth=3]}
