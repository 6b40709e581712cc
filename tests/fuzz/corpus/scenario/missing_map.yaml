map: {image: nowhere/none.png}
agents: [[1, 1]]
