map: {image: map.png}
agents: [[2, 2]]
auction: {widths: [3, 2], depth: 3}
name: ../escape
