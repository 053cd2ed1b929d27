# skyrender scene reference: every key, with its default and what it means.
# Unknown keys are errors; every value is type- and range-checked (errors name file:line:column).
# Relative paths in a scene are relative to the scene file's folder, except output.dir, which is
# relative to the working directory. Units are in the key names (_m metres, _deg degrees, _s seconds).

output:
  dir: out                    # output folder (overridden by `render --out`)
  formats: [exr, png]         # exr: scene-linear half float + metadata; png: display-referred (OCIO)
  width: 1280                 # pixels, 1..16384 (and at most 8192*8192 pixels in all)
  height: 720
  exr_compression: zip        # none, piz, zip, zips, rle, dwaa, b44 (zip: lossless, deflate on 16-line blocks, the least CPU for a compressed lossless file on rendered frames; dwaa, b44 lossy)
  exr_zip_level: 1            # 1..9, for zip and zips: 1 the project's fast deflate encoder; 2..9 libdeflate's levels (on the demo's EXRs level 2 takes ~2.5x the CPU of level 1 for files ~20 % smaller)
  png_compression_level: 1    # 0..9: 1 the fast encoder; 0 stored; 2..9 libdeflate's levels (smaller files for more CPU)
  aovs: []                    # EXR layers beside the beauty R,G,B (overridden by `render --aovs`; docs/pipeline.md):
                              #   depth (Z: float32, m along the view ray to the hit, +inf for sky), transmittance
                              #   (transmittance.R/G/B), inscatter (inscatter.R/G/B, kcd/m^2), object (object.R/G/B:
                              #   the lit object before the atmosphere, kcd/m^2), hit (0 sky, 1 terrain, 2 ground
                              #   sphere); `all`: every layer. beauty = object * transmittance + inscatter (sky:
                              #   object 0, transmittance 0, inscatter the sky). Needs exr in formats.

camera:
  vertical_fov_deg: 45        # pinhole camera, vertical field of view (0.1..179)

flight:                       # required
  fps: 24                     # frames per second of flight time
  keyframes:                  # at least one; times strictly increasing; frames at t0 + i/fps up to the last time
    - time_s: 0
      position_m: [0, 0, 1000]  # x east, y north (m, in the tangent plane at the terrain centre), altitude above the ground sphere (0..60000)
      heading_deg: 0            # clockwise from north
      pitch_deg: 0              # up positive (-90..90)
      roll_deg: 0               # right wing down positive
      # look_at_m: [x, y, altitude]   # instead of heading/pitch: look at a target (roll 0)
    # Positions follow a C1 cubic (Catmull-Rom tangents); orientations are slerped between keyframes,
    # or, when every keyframe has look_at_m, the target follows the same spline.

sun:                          # the sun at the terrain centre (it is at infinity: observers elsewhere see it shifted by the curvature)
  zenith_deg: 45              # 0..120 (models state what they cover: `skyrender info`, and refuse the rest)
  azimuth_deg: 180            # clockwise from north
  # keyframes:                # instead of a fixed sun: [{time_s, zenith_deg, azimuth_deg}], linear in time
  #   - {time_s: 0, zenith_deg: 80, azimuth_deg: 250}
  #   - {time_s: 10, zenith_deg: 92, azimuth_deg: 255}

atmosphere:                   # defaults: the reference atmosphere of the project (docs/spec/reference-atmosphere.md); docs/atmosphere.md
  # preset: continental_clean # an aerosol type (OPAC): sets the next four keys' aerosol values and the amount; keys below override it
  turbidity: 3                # T = (t_molecules + t_aerosols) / t_molecules at 550 nm; 1..20 (models cover 1.5..10 or less)
  # aerosol_optical_depth_550: 0.2169   # the amount as a sun photometer gives it, instead of turbidity (not both)
  angstrom_alpha: 1.3         # aerosol optical depth ~ lambda^-alpha
  aerosol_scale_height_m: 1200
  aerosol_single_scattering_albedo: 0.9
  aerosol_g: 0.8              # Cornette-Shanks asymmetry
  ozone_column_du: 300
  ground_albedo: 0.1          # Lambertian ground sphere beyond the terrain (and in the solver)
  rayleigh_scale_height_m: 8000
  molecular_profile: exponential   # exponential | us1976

terrain:
  type: fbm                   # fbm (procedural) | heightmap | none (sky and ground sphere only: no BVH)
  shadows: true               # occlusion rays toward the sun
  fbm:
    seed: 1
    size_m: 200000            # square side
    samples: 1025             # per side
    relief_m: 3000            # highest minus lowest point
    octaves: 10
    base_wavelength_m: 40000
    persistence: 0.5
  heightmap:
    file: ""                  # 16-bit PNG (0..65535 -> 0..height_scale_m) or float TIFF/EXR (value * height_scale_m)
    metres_per_texel: 30
    height_scale_m: 1
    height_offset_m: 0
    albedo_file: ""           # optional colour texture (sRGB-encoded if 8/16-bit), resampled to the grid

model:
  name: hoffman-preetham      # reference | thesis | hoffman-preetham | nielsen | preetham | none
  lut:                        # thesis only
    file: ""                  # empty: the shipped configs/lut/default.lut
    bake_if_missing: false
  interpolation: log-luminance  # thesis: log-luminance | lagrange (the thesis's 4-point scheme)
  scattering_orders: 0        # reference: 0 = to convergence; 1 = single scattering; 2 = second order

colour:
  ocio_config: ""             # empty: the embedded configs/ocio/config.ocio
  display: sRGB
  view: Tone-mapped           # Tone-mapped (ACES 1.0 SDR video), Standard (plain sRGB transfer), Raw
  exposure_ev100: 13          # display-linear = L / (1.2 * 2^ev100), L in cd/m^2 (ISO 12232 saturation-based)

cache_dir: ""                 # precomputed tables; empty: $XDG_CACHE_HOME/skyrender or ~/.cache/skyrender
