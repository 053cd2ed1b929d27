# Made by: skyrender fit-atmosphere data/measured-sky/kider_2013-05-27_*.csv --altitude-m 0 --out data/measured-sky/fitted_four_scans.yaml
# skyrender fit-atmosphere: the reference solver's atmosphere fitted to 4 measured skies (observer 0 m, directions within 10 deg of the sun left out), free: aerosol_optical_depth_550,angstrom_alpha,aerosol_single_scattering_albedo,aerosol_g
#   kider_2013-05-27_0930.csv: 79 samples, luminance RMS 7.67 %, shape RMS 8 %, |dxy| median 0.00682, zenith model/measured 0.939
#   kider_2013-05-27_1030.csv: 78 samples, luminance RMS 5.91 %, shape RMS 6.21 %, |dxy| median 0.00575, zenith model/measured 0.949
#   kider_2013-05-27_1145.csv: 79 samples, luminance RMS 7.7 %, shape RMS 8.08 %, |dxy| median 0.00469, zenith model/measured 1.06
#   kider_2013-05-27_1245.csv: 78 samples, luminance RMS 9.04 %, shape RMS 9.4 %, |dxy| median 0.00461, zenith model/measured 1.07
#   all: 314 samples, luminance RMS 7.66 %, shape RMS 8.14 %, |dxy| median 0.00535, zenith model/measured 0.939
# search: 35 evaluations on tables at resolution 0.5, 21.5 s; full resolution: 0 evaluations, 10.5 s; search tables against full ones at the result: luminance RMS 0.244 %
atmosphere:
  turbidity: 2.1259730736868994  # aerosol_optical_depth_550 0.122125
  angstrom_alpha: 1.3472868953275938
  aerosol_single_scattering_albedo: 0.51972231986063622
  aerosol_g: 0.56444142647446582
  aerosol_scale_height_m: 1200
  ozone_column_du: 300
  ground_albedo: 0.10000000000000001
  rayleigh_scale_height_m: 8000
  molecular_profile: exponential
