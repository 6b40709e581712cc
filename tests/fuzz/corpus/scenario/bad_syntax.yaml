map: {image: map.png
agents: [[2, 2]
