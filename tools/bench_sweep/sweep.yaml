# The sweep tools/bench-sweep.sh times: 100 talking variations of a 3 s, 480x480 timeline.
format: omokage-timeline/1
actor: builtin:synthetic
video: {width: 480, height: 480, fps: 30}
duration: 3
smooth: true
background: "#1c2230"
keyframes:
  - {time: 0, yaw: 0, pitch: 0, expression: {neutral: 1}}
  - {time: 1, yaw: 20, pitch: 5, expression: {smiling: 1}}
  - {time: 2, yaw: -20, pitch: -5, expression: {neutral: 1}}
speech:
  - {time: 0.2, text: "Hello there.", voice: en}
sweep:
  count: 100
  seed: 1
  variables:
    amplitude: {paths: [keyframes.1.yaw, -keyframes.2.yaw], range: [5, 30]}
    nod: {paths: [keyframes.1.pitch, -keyframes.2.pitch], range: [0, 10]}
    mood: {path: keyframes.1.expression, list: [{smiling: 1}, {angry: 1}, {surprised: 1}, {smiling: 0.5, neutral: 0.5}]}
    text: {path: speech.0.text, list: ["Hello there.", "Good morning.", "How are you?", "Nice to meet you."]}
    voice: {path: speech.0.voice, list: [en, en-us, en+f3, de]}
