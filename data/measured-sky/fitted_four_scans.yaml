# Made by: skyrender fit-atmosphere data/measured-sky/kider_2013-05-27_*.csv --altitude-m 0 --out data/measured-sky/fitted_four_scans.yaml
# skyrender fit-atmosphere: the reference solver's atmosphere fitted to 4 measured skies (observer 0 m, directions within 10 deg of the sun left out), free: aerosol_optical_depth_550,angstrom_alpha,aerosol_single_scattering_albedo,aerosol_g
#   kider_2013-05-27_0930.csv: 79 samples, luminance RMS 7.68 %, shape RMS 8 %, |dxy| median 0.00695, zenith model/measured 0.94
#   kider_2013-05-27_1030.csv: 78 samples, luminance RMS 5.92 %, shape RMS 6.21 %, |dxy| median 0.00586, zenith model/measured 0.95
#   kider_2013-05-27_1145.csv: 79 samples, luminance RMS 7.73 %, shape RMS 8.1 %, |dxy| median 0.00479, zenith model/measured 1.07
#   kider_2013-05-27_1245.csv: 78 samples, luminance RMS 9.06 %, shape RMS 9.43 %, |dxy| median 0.00462, zenith model/measured 1.07
#   all: 314 samples, luminance RMS 7.68 %, shape RMS 8.15 %, |dxy| median 0.0055, zenith model/measured 0.94
# search: 35 evaluations on tables at resolution 0.5, 188 s; full resolution: 15 evaluations, 983 s; search tables against full ones at the result: luminance RMS 0.244 %
atmosphere:
  turbidity: 2.1295705165176679  # aerosol_optical_depth_550 0.122516
  angstrom_alpha: 1.3627967923164384
  aerosol_single_scattering_albedo: 0.5195044131743719
  aerosol_g: 0.56472427472252784
  aerosol_scale_height_m: 1200
  ozone_column_du: 300
  ground_albedo: 0.10000000000000001
  rayleigh_scale_height_m: 8000
  molecular_profile: exponential
