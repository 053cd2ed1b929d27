# The atmosphere Bruneton 2016 ("A Qualitative and Quantitative Evaluation of 8 Clear Sky Models",
# IEEE TVCG) inverted from these scans (README.md here): aerosol optical depth 0.04 (lambda / 1 um)^-0.8,
# so 0.04 * 0.55^-0.8 = 0.0645 at 550 nm; single-scattering albedo 0.8; Cornette-Shanks g 0.7; scale
# height 1.2 km. The other keys keep the reference atmosphere's values (ozone 300 DU, ground albedo
# 0.1, exponential molecules with an 8 km scale height). For `skyrender sky --atmosphere` and
# scripts/validate_measured.py --atmosphere.
aerosol_optical_depth_550: 0.0645
angstrom_alpha: 0.8
aerosol_single_scattering_albedo: 0.8
aerosol_g: 0.7
aerosol_scale_height_m: 1200
