# The paper's Fig. 7: weights (smiling, neutral, angry) = (1,0,0), (1/2,1/2,0), (0,1,0),
# (0,1/2,1/2), (0,0,1), each shown at a different head direction, held for a moment.
format: omokage-timeline/1
actor: builtin:synthetic
video: {width: 512, height: 512, fps: 30}
output: fig7-expression-weights.mp4
ease: ease-in-out
idle: off                     # the paper's poses exactly, without the head's idle sway
keyframes:
  - {time: 0.0, yaw: -25, pitch: 5, expression: {smiling: 1}}
  - {time: 1.0, yaw: -25, pitch: 5}
  - {time: 2.0, yaw: -12, pitch: -5, expression: {smiling: 0.5, neutral: 0.5}}
  - {time: 3.0, yaw: -12, pitch: -5}
  - {time: 4.0, yaw: 0, pitch: 0, expression: {neutral: 1}}
  - {time: 5.0, yaw: 0, pitch: 0}
  - {time: 6.0, yaw: 12, pitch: 5, expression: {neutral: 0.5, angry: 0.5}}
  - {time: 7.0, yaw: 12, pitch: 5}
  - {time: 8.0, yaw: 25, pitch: -5, expression: {angry: 1}}
  - {time: 9.0, yaw: 25, pitch: -5}
