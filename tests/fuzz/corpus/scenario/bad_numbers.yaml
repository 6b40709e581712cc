runs: 1e12
map: {image: map.png, agent_radius: .nan}
agents: [[2, .inf]]
mission: {max_steps: 1e15}
auction: {alpha: 1, widths: [1000000], depth: 4, reward: -1}
