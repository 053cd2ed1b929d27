# A valid scene of 3 frames: the override cases of manifest.tsv give it bad command-line values.
output: {width: 32, height: 18}
flight:
  fps: 2
  keyframes:
    - {time_s: 0, position_m: [0, -20000, 3000], heading_deg: 10, pitch_deg: -5}
    - {time_s: 1, position_m: [0, -19000, 3000], heading_deg: 10, pitch_deg: -5}
terrain: {fbm: {samples: 65, size_m: 50000}}
