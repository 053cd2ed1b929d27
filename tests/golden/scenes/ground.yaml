# Golden frame: an observer 1.5 km above the ground (within the ground-level models' range:
# hosek-wilkie, cie-clear, cie-overcast refuse above 2 km), the sun 50 deg from the zenith to the
# side, looking level across low hills to the horizon (sky, haze over far terrain, lit slopes).
output: {dir: out/golden/ground, formats: [exr, png], width: 96, height: 54}
camera: {vertical_fov_deg: 50}
flight:
  keyframes:
    - {time_s: 0, position_m: [0, -25000, 1500], heading_deg: 10, pitch_deg: -3}
sun: {zenith_deg: 50, azimuth_deg: 120}
atmosphere: {turbidity: 3}
terrain: {fbm: {samples: 129, size_m: 80000, relief_m: 900}}
