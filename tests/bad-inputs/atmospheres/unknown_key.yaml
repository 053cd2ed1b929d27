turbidity: 2
aerosol_gg: 0.7
