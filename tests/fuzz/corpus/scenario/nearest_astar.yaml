map: {image: map.png, agent_radius: 1}
agents: [[3, 3], [25, 3]]
tasks: {initial: 4}
mission: {max_steps: ~}
auction: {method: nearest, nearest: 2, solver: exact, planner: astar, idle: wait}
render: ~
