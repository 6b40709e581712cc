runs: "5"
seed: -1
map: {image: [map.png]}
agents: 3
