atmosphere:
  aerosol_single_scattering_albedo: 1.5
