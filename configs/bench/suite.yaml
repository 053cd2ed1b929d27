# The default bench suite: `skyrender bench configs/bench/suite.yaml --out bench-out`
# (docs/bench.md). Every key is listed; commented values are the defaults.
#
# A scene is one camera pose, one sun and one turbidity over the suite's fBm terrain (the default
# terrain of configs/scenes/reference.yaml: 200 km square, 3 km relief; built once for the suite).
# The suite covers sunrise (sun in the east), noon and sunset (west); turbidity 2, 4 and 8;
# observer altitudes 0.5, 3, 10, 20 and 30 km; looking toward and away from the sun; terrain near
# (pitched down) and far (level: distant mountains, the horizon and the ground beyond the patch).
# The low scenes stand in the western basin (x = -40 km, y = 30 km, ground about 120 m) with the
# mountain ranges to the east (x > 0, up to 2.7 km).

width: 320                 # every frame, pixels
height: 180
warmup_frames: 1           # per scene and model, untimed (>= 1)
timed_frames: 9            # per scene and model (>= 5); the median is reported
vertical_fov_deg: 60
shadows: true              # occlusion rays toward the sun
models: [reference, precomputed, thesis, hoffman-preetham, nielsen, preetham, hosek-wilkie, cie-clear, cie-overcast, none]   # default: every model of the build
truth: reference           # the errors are measured against this model's frame
exposure_ev100: auto       # auto: per scene, EV100 = log2(median truth luminance * 100 / 12.5); or a number
colour: {display: sRGB, view: Tone-mapped}   # of the embedded OCIO config
# terrain: {seed: 1, size_m: 200000, samples: 1025, relief_m: 3000}
# atmosphere: {ground_albedo: 0.1, aerosol_g: 0.8}
# cache_dir: ""            # the reference solver's tables; default $XDG_CACHE_HOME/skyrender

# Keys of a scene: name, x_m, y_m (map position, default 0, 0), altitude_m (above the ground
# sphere), sun_zenith_deg, sun_azimuth_deg (clockwise from north), turbidity, pitch_deg, and one of
# look (toward-sun | away-from-sun: the heading is the sun's azimuth, or opposite) or heading_deg.
scenes:
  # 0.5 km, in the basin.
  - {name: sunrise_T2_0.5km_toward_far, x_m: -40000, y_m: 30000, altitude_m: 500, sun_zenith_deg: 86, sun_azimuth_deg: 90, turbidity: 2, look: toward-sun, pitch_deg: 2}
  - {name: noon_T4_0.5km_away_near, x_m: -40000, y_m: 30000, altitude_m: 500, sun_zenith_deg: 30, sun_azimuth_deg: 180, turbidity: 4, look: away-from-sun, pitch_deg: -12}
  - {name: sunset_T8_0.5km_toward_far, x_m: -40000, y_m: 30000, altitude_m: 500, sun_zenith_deg: 87, sun_azimuth_deg: 270, turbidity: 8, look: toward-sun, pitch_deg: 2}
  # 3 km, above the terrain centre.
  - {name: noon_T2_3km_toward_near, altitude_m: 3000, sun_zenith_deg: 30, sun_azimuth_deg: 180, turbidity: 2, look: toward-sun, pitch_deg: -20}
  - {name: sunrise_T4_3km_away_far, altitude_m: 3000, sun_zenith_deg: 85, sun_azimuth_deg: 90, turbidity: 4, look: away-from-sun, pitch_deg: 0}
  - {name: sunset_T4_3km_toward_near, altitude_m: 3000, sun_zenith_deg: 86, sun_azimuth_deg: 270, turbidity: 4, look: toward-sun, pitch_deg: -15}
  - {name: noon_T8_3km_away_far, altitude_m: 3000, sun_zenith_deg: 35, sun_azimuth_deg: 180, turbidity: 8, look: away-from-sun, pitch_deg: 0}
  # 10 km.
  - {name: sunrise_T8_10km_toward_far, altitude_m: 10000, sun_zenith_deg: 85, sun_azimuth_deg: 90, turbidity: 8, look: toward-sun, pitch_deg: -2}
  - {name: noon_T4_10km_away_near, altitude_m: 10000, sun_zenith_deg: 30, sun_azimuth_deg: 180, turbidity: 4, look: away-from-sun, pitch_deg: -35}
  - {name: sunset_T2_10km_away_far, altitude_m: 10000, sun_zenith_deg: 86, sun_azimuth_deg: 270, turbidity: 2, look: away-from-sun, pitch_deg: 0}
  # 20 km.
  - {name: noon_T2_20km_toward_far, altitude_m: 20000, sun_zenith_deg: 40, sun_azimuth_deg: 180, turbidity: 2, look: toward-sun, pitch_deg: 0}
  - {name: sunrise_T4_20km_toward_far, altitude_m: 20000, sun_zenith_deg: 86, sun_azimuth_deg: 90, turbidity: 4, look: toward-sun, pitch_deg: -3}
  - {name: sunset_T8_20km_away_near, altitude_m: 20000, sun_zenith_deg: 86, sun_azimuth_deg: 270, turbidity: 8, look: away-from-sun, pitch_deg: -40}
  # 30 km.
  - {name: noon_T4_30km_away_far, altitude_m: 30000, sun_zenith_deg: 30, sun_azimuth_deg: 180, turbidity: 4, look: away-from-sun, pitch_deg: 0}
  - {name: sunrise_T2_30km_toward_near, altitude_m: 30000, sun_zenith_deg: 86, sun_azimuth_deg: 90, turbidity: 2, look: toward-sun, pitch_deg: -30}
  - {name: sunset_T8_30km_toward_far, altitude_m: 30000, sun_zenith_deg: 87, sun_azimuth_deg: 270, turbidity: 8, look: toward-sun, pitch_deg: -3}
