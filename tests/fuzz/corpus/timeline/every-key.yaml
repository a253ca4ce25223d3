format: omokage-timeline/1
actor: builtin:synthetic
video: {width: 320, height: 240, fps: 25, crf: 23, preset: veryfast}
output: out/every-key.mp4
duration: 6
smooth: true
idle: {amount: 1.5, seed: 3}
ease: ease-out
background: {image: backdrop.png, colour: "#123"}
keyframes:
  - {time: 0, yaw: -20, pitch: 5, roll: 2, scale: 1.2, offset: [4, -3], background: [10, 20, 30], texture: blend, expression: {neutral: 0.5, smiling: 0.5}, ease: "cubic-bezier(0.3, 0.1, 0.7, 1.0)"}
  - {time: 2.5, yaw: 20, texture: smiling, ease: step}
  - {time: 4, expression: {angry: 1.5, neutral: -0.5}}
speech:
  - {time: 0.5, text: "Hello there.", voice: en+f3, rate: 150}
  - {time: 3.0, audio: take.wav, timing: take.txt}
