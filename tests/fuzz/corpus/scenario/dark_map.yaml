map: {image: dark.png}
agents: [[1, 1]]
