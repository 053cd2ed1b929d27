# Everyday flight: `skyrender bench configs/bench/flight.yaml --out flight-out` (docs/bench.md).
# Scenes a pilot sees on an ordinary day rather than the default suite's extremes: observer 1-25 km
# over the suite's terrain, sun zenith 15-80 deg, turbidity 2 and 4, level flight, side-lit
# (sun abeam) and looking down. Keys as in configs/bench/suite.yaml.

width: 320
height: 180
warmup_frames: 1
timed_frames: 5
vertical_fov_deg: 60
shadows: true
models: [reference, precomputed, thesis, nielsen, none]
truth: reference
exposure_ev100: auto
colour: {display: sRGB, view: Tone-mapped}

scenes:
  - {name: climb_T2_1km_level, altitude_m: 1000, sun_zenith_deg: 40, sun_azimuth_deg: 150, turbidity: 2, heading_deg: 0, pitch_deg: -3}
  - {name: cruise_T4_2km_sidelit, altitude_m: 2000, sun_zenith_deg: 55, sun_azimuth_deg: 120, turbidity: 4, heading_deg: 30, pitch_deg: -8}
  - {name: cruise_T2_5km_down, altitude_m: 5000, sun_zenith_deg: 25, sun_azimuth_deg: 200, turbidity: 2, heading_deg: 90, pitch_deg: -30}
  - {name: cruise_T4_8km_level, altitude_m: 8000, sun_zenith_deg: 70, sun_azimuth_deg: 240, turbidity: 4, heading_deg: 180, pitch_deg: -2}
  - {name: cruise_T2_12km_sidelit, altitude_m: 12000, sun_zenith_deg: 15, sun_azimuth_deg: 180, turbidity: 2, heading_deg: 90, pitch_deg: -10}
  - {name: high_T4_18km_down, altitude_m: 18000, sun_zenith_deg: 45, sun_azimuth_deg: 100, turbidity: 4, heading_deg: 300, pitch_deg: -25}
  - {name: high_T2_25km_level, altitude_m: 25000, sun_zenith_deg: 60, sun_azimuth_deg: 270, turbidity: 2, heading_deg: 0, pitch_deg: -4}
  - {name: evening_T4_3km_level, altitude_m: 3000, sun_zenith_deg: 80, sun_azimuth_deg: 260, turbidity: 4, heading_deg: 200, pitch_deg: -4}
