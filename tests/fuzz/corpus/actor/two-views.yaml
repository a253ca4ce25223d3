format: omokage-actor/1
name: fuzz
points: 6
triangles: mesh.tri
stable: [0, 1, 2, 3, 4]
views:
  - image: left.png
    points: left.pts
    expression: neutral
  - image: right.png
    points: right.pts
    expression: neutral
