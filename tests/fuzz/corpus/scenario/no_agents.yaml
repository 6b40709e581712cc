map: {image: map.png}
agents: []
