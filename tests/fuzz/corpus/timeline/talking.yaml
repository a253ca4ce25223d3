# A talking head: the built-in synthetic actor says two lines while turning its head.
# The mouth follows the phonemes (espeak-ng); the voice is the MP4's AAC audio track.
# No duration is written, so the video lasts until the later of the last keyframe (4.5 s)
# and the end of the speech (about 7.2 s): the head holds its last pose while it talks on.
#   omokage render timelines/talking.yaml -o talking.mp4
format: omokage-timeline/1
actor: builtin:synthetic
video: {width: 480, height: 480, fps: 30, crf: 20, preset: medium}
output: talking.mp4
keyframes:
  - time: 0.0
    yaw: -15
    expression: {neutral: 1}
    ease: ease-in-out
  - time: 2.5
    yaw: 10
    pitch: 5
    expression: {smiling: 0.6, neutral: 0.4}   # smiling while talking stays partly smiling
    ease: ease-in-out
  - time: 4.5
    yaw: 0
    expression: {neutral: 1}
speech:
  - time: 0.4
    text: "Hello, I am a virtual actor."
    voice: en
  - time: 2.8
    text: "My mouth moves with every word I say, and the video lasts until I stop."
    voice: en-us
    rate: 160
