format: omokage-actor/1
name: fuzz
points: 6
triangles: [[0, 2, 1], [0, 3, 2], [2, 3, 4], [1, 2, 4], [0, 1, 5]]
stable: [0, 1, 2, 3]
reference:
  0: [8.0, 10.0, 2.0]
  1: [24.0, 10.0, 2.0]
  2: [16.0, 16.0, -6.0]
  3: [10.0, 23.0, 0.0]
views:
  - {image: left.png, points: left.pts, expression: neutral}
  - {image: right.png, points: right.pts, expression: neutral}
  - {image: left.png, points: left.pts, expression: smiling}
  - {image: right.png, points: right.pts, expression: smiling}
