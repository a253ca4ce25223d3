# The paper's Fig. 5: neutral -> angry in equal steps, three times, one after another:
#   0-3 s  the neutral photos' texture only
#   3-6 s  the angry photos' texture only
#   6-9 s  the weighted blend of both (method §3.2.2)
# Single textures look worse as the deformation grows; the blend looks natural throughout.
format: omokage-timeline/1
actor: builtin:synthetic
video: {width: 512, height: 512, fps: 30}
output: fig5-neutral-to-angry.mp4
duration: 9
idle: off                     # the paper's poses exactly, without the head's idle sway
keyframes:
  - {time: 0.0, yaw: -10, expression: {neutral: 1}, texture: neutral, scale: 1.3}
  - {time: 2.5, expression: {angry: 1}, ease: step}
  - {time: 3.0, expression: {neutral: 1}, texture: angry}
  - {time: 5.5, expression: {angry: 1}, ease: step}
  - {time: 6.0, expression: {neutral: 1}, texture: blend}
  - {time: 8.5, expression: {angry: 1}}
