# The demo: a climb from a mountain basin, about 1 km above its floor, to 12 km over the range,
# late in the afternoon (sun 10 deg above the horizon in the south-west, on the left of the
# flight). At the start the walls of the basin rise above the camera, their sunlit faces beside
# the long shadows they cast across the floor; on the climb the range opens up, ridge behind
# ridge, into the haze over the plain beyond, and the sky above the horizon deepens from the pale
# blue of the low haze to the darker blue of 12 km (the thesis model interpolates its sky and
# aerial perspective to the observer's altitude every frame). `./scripts/demo.sh` renders it into
# out/demo/ (4 s at 24 fps, 97 frames, 1280x720) with a preview video and a contact sheet.
output:
  dir: out/demo
  formats: [exr, png]
  width: 1280
  height: 720
camera:
  vertical_fov_deg: 40
flight:
  fps: 24
  keyframes:
    - {time_s: 0, position_m: [34000, -36000, 2200], heading_deg: 315, pitch_deg: -1}
    - {time_s: 2, position_m: [31000, -33000, 6500], heading_deg: 312, pitch_deg: -7}
    - {time_s: 4, position_m: [27000, -29000, 12000], heading_deg: 308, pitch_deg: -10}
sun:
  zenith_deg: 80
  azimuth_deg: 225
atmosphere:
  turbidity: 2
terrain:
  type: fbm
  shadows: true
  fbm:
    samples: 2049             # 98 m between samples: the ridges near the camera stay sharp
    relief_m: 4000            # a range of 3-3.8 km peaks around basins and valleys at 1-1.5 km
    base_wavelength_m: 30000
model:
  name: thesis
colour:
  view: Tone-mapped
  exposure_ev100: 11.5
