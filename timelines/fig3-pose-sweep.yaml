# The paper's Fig. 3: one expression, directions given by angles. The head visits the
# nine poses yaw -30/0/+30 by pitch -20/0/+20 (a raster, pausing at each).
format: omokage-timeline/1
actor: builtin:synthetic
video: {width: 512, height: 512, fps: 30}
output: fig3-pose-sweep.mp4
ease: ease-in-out
idle: off                     # the paper's poses exactly, without the head's idle sway
keyframes:
  - {time: 0.0, yaw: -30, pitch: 20, expression: {neutral: 1}}
  - {time: 0.5, yaw: -30, pitch: 20}
  - {time: 1.5, yaw: 0, pitch: 20}
  - {time: 2.0, yaw: 0, pitch: 20}
  - {time: 3.0, yaw: 30, pitch: 20}
  - {time: 3.5, yaw: 30, pitch: 20}
  - {time: 4.5, yaw: 30, pitch: 0}
  - {time: 5.0, yaw: 30, pitch: 0}
  - {time: 6.0, yaw: 0, pitch: 0}
  - {time: 6.5, yaw: 0, pitch: 0}
  - {time: 7.5, yaw: -30, pitch: 0}
  - {time: 8.0, yaw: -30, pitch: 0}
  - {time: 9.0, yaw: -30, pitch: -20}
  - {time: 9.5, yaw: -30, pitch: -20}
  - {time: 10.5, yaw: 0, pitch: -20}
  - {time: 11.0, yaw: 0, pitch: -20}
  - {time: 12.0, yaw: 30, pitch: -20}
  - {time: 12.5, yaw: 30, pitch: -20}
