map: {image: corrupt.png}
agents: [[1, 1]]
