aerosol_optical_depth_550: .nan
