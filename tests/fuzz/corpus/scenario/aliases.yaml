base: &b {image: map.png}
map: *b
agents: &a [[2, 2], [3, 3]]
tasks: {points: *a}
