map: {image: map.png}
agents: [[11.5, 10], [-1, 3], [40, 40]]
tasks: {points: [[12, 12]]}
