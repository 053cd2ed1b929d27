output:
  width: 32
  height: 18
  formats: [png]
  aovs: [depth]
flight:
  keyframes:
    - {time_s: 0, position_m: [0, -20000, 3000], heading_deg: 10, pitch_deg: -5}
terrain: {fbm: {samples: 65, size_m: 50000}}
