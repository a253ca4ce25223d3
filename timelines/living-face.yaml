# A living face on the built-in synthetic actor: the six basic expressions one after
# another, then a spoken line while the head turns and the eyes keep looking into the
# lens, a glance aside, and a slow blink the keyframes set at 13 s. Between the
# keyframes the head still sways and breathes (idle motion), and the eyes blink on their
# own (blink: auto, seeded).
#   omokage render timelines/living-face.yaml -o living-face.mp4
#   omokage still timelines/living-face.yaml --times 1.5,3,4.5,6,7.5,9,11.4,12.2,12.6,13 -o strip.png
format: omokage-timeline/1
actor: builtin:synthetic
video: {width: 480, height: 480, fps: 30, crf: 20, preset: medium}
output: living-face.mp4
smooth: true
background: "#20262e"
blink: {seed: 7, per_minute: 17}     # natural blinks; the same seed gives the same ones
idle: {amount: 1, seed: 7, nods: true}   # a degree or two of sway, breathing, nods as it speaks
keyframes:
  - {time: 0.0, yaw: 0, pitch: 0, expression: {neutral: 1}, scale: 1.3, offset: [0, 50]}
  - {time: 1.5, yaw: -18, pitch: 4, expression: {smiling: 1}}      # happiness
  - {time: 3.0, yaw: -8, pitch: 10, expression: {sad: 1}}          # sadness: looks down
  - {time: 4.5, yaw: 12, pitch: -6, expression: {surprised: 1}}    # surprise
  - {time: 6.0, yaw: 20, pitch: -2, expression: {afraid: 1}}       # fear
  - {time: 7.5, yaw: 4, pitch: 6, roll: -4, expression: {angry: 1}}   # anger
  - {time: 9.0, yaw: -14, pitch: 0, roll: 3, expression: {disgusted: 1}}  # disgust
  - {time: 10.5, yaw: 0, roll: 0, expression: {smiling: 0.5, neutral: 0.5}, gaze: camera}
  - {time: 11.4, yaw: -16, pitch: 4}  # the eyes stay on the lens while the head turns
  - {time: 12.2, yaw: 14, pitch: -3, gaze: camera}
  - {time: 12.6, blink: 0, gaze: [-20, 8]}   # a glance up and aside
  - {time: 13.0, blink: 1}           # a slow, deliberate blink the keyframes set
  - {time: 13.6, blink: 0, yaw: 0, pitch: 0, gaze: camera}
  - {time: 14.0, yaw: 0}
speech:
  - time: 10.6
    text: "I smile, I frown, I talk, and I never forget to blink."
    voice: en
