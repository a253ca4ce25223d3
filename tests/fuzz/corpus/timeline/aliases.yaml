format: omokage-timeline/1
actor: builtin:synthetic
defaults: &pose {yaw: 10, pitch: -5}
keyframes:
  - {time: 0, <<: *pose}
  - {time: 1, yaw: 0}
