# The benchmark frame: a low-level flight at 1.5 km over the default procedural terrain late in
# the afternoon, toward the mountains in the north-east, the sun low in the east. Its first frame
# at 1280x720 is the frame of bench/render_bench.cpp (BM_Frame and the stages) and
# bench/frame_instructions.cpp, on which docs/performance.md and docs/raytrace.md measure.
output:
  dir: out/bench-frame
  formats: [exr, png]
  width: 1280
  height: 720
camera:
  vertical_fov_deg: 40
flight:
  fps: 24
  keyframes:
    - {time_s: 0, position_m: [2000, -30000, 1500], heading_deg: 40, pitch_deg: -3}
    - {time_s: 2, position_m: [2700, -29300, 1530], heading_deg: 44, pitch_deg: -3}
    - {time_s: 4, position_m: [3500, -28600, 1580], heading_deg: 50, pitch_deg: -2.5, roll_deg: 5}
sun:
  zenith_deg: 75
  azimuth_deg: 110
atmosphere:
  turbidity: 2.5
terrain:
  type: fbm
  shadows: true
model:
  name: thesis
colour:
  view: Tone-mapped
  exposure_ev100: 12
