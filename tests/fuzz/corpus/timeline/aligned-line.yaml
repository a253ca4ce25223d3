format: omokage-timeline/1
actor: builtin:synthetic
video: {width: 96, height: 96, fps: 10}
keyframes:
  - {time: 0, expression: {neutral: 1}}
speech:
  - {time: 0.5, audio: take.wav, text: "Mama bought a map.", voice: en-us, rate: 140, pitch: 40}
