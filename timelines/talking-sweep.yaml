# A sweep: six talking heads from one description (docs/sweeps.md). Each variation turns
# its head as far one way as the other, by an amplitude drawn from 5..30 degrees, smiles,
# frowns or looks surprised at the turn, and says one of three lines in one of four
# voices; the seed decides which, the same on every run and machine.
#   omokage render timelines/talking-sweep.yaml --jobs 2
#   -> timelines/talking-sweep/000.mp4, 000.jsonl, ..., 005.mp4, 005.jsonl, manifest.jsonl
format: omokage-timeline/1
actor: builtin:synthetic
video: {width: 480, height: 480, fps: 30, crf: 20}
duration: 5
smooth: true
background: "#1c2230"
keyframes:
  - {time: 0, yaw: 0, expression: {neutral: 1}}
  - {time: 1.5, yaw: 20, expression: {smiling: 1}}
  - {time: 3.5, yaw: -20, expression: {neutral: 1}}
  - {time: 5, yaw: 0}
speech:
  - {time: 0.4, text: "Hello there.", voice: en}
sweep:
  count: 6
  seed: 1
  variables:
    amplitude: {paths: [keyframes.1.yaw, -keyframes.2.yaw], range: [5, 30]}
    mood: {path: keyframes.1.expression, list: [{smiling: 1}, {angry: 1}, {surprised: 1}]}
    line:
      path: speech.0.text
      list: ["Hello there.", "Good morning, how are you today?", "Nice to meet you."]
    voice: {path: speech.0.voice, list: [en, en-us, en+f3, de]}
