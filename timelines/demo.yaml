# What omokage does, in nine seconds: a face made from a few photos turns, tilts and
# changes expression; the camera pushes in and the background shifts colour.
format: omokage-timeline/1
actor: builtin:synthetic
video: {width: 640, height: 640, fps: 30, crf: 18, preset: medium}
output: demo.mp4
smooth: true          # head turns through the keyframes without velocity jumps
background: "#1c2230"
keyframes:
  - {time: 0.0, yaw: 0, pitch: 0, roll: 0, expression: {neutral: 1}, scale: 1.0,
     offset: [0, 0]}
  - {time: 1.5, yaw: -28, pitch: 8, expression: {smiling: 1}}
  - {time: 3.0, yaw: 25, pitch: -6, roll: -6, expression: {surprised: 1}, scale: 1.0}
  - {time: 4.5, yaw: 10, pitch: 12, roll: 4, expression: {angry: 1}, background: "#301c1c"}
  - {time: 6.0, yaw: -15, pitch: -4, roll: 0, expression: {smiling: 0.5, neutral: 0.5},
     scale: 1.2, offset: [0, 10]}
  - {time: 7.5, yaw: 0, pitch: 0, expression: {smiling: 1}, background: "#1c2230"}
  - {time: 9.0, yaw: 0, pitch: 0, scale: 1.0, offset: [0, 0]}
