map: {image: map.png}
agents: [[2, 2]]
auction: {dpeth: 3}
depth: 2
render: {video: yes, fps: 1000}
