turbidity: 2
aerosol_optical_depth_550: 0.1
