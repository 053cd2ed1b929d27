# core/: everything that is not the command line or Embree. One static library per concept, in
# the order of the pipeline: scene -> frame plan -> ray cast -> lighting -> model -> writers
# (docs/architecture.md). The order below is the order of dependency.
add_subdirectory(common)       # Earth geometry, errors, atomic files, float lanes, hashes     (sr_common)
add_subdirectory(spectral)     # the 48-wavelength spectrum, CIE data, colour, gamut           (sr_spectral)
add_subdirectory(atmosphere)   # the reference atmosphere: coefficients, optical depth         (sr_atmosphere)
add_subdirectory(radiative)    # the spectral multiple-scattering solver                       (sr_radiative)
add_subdirectory(terrain)      # heightfields: fBm, heightmaps, sampling, normals              (sr_terrain)
add_subdirectory(scene)        # the Scene value, camera and flight path                       (sr_scene)
add_subdirectory(config)       # scene YAML -> a validated Scene                               (sr_config)
add_subdirectory(measured)     # measured sky files for validation and fit-atmosphere          (sr_measured)
add_subdirectory(sky)          # the model interface, the models, the one model registry      (sr_sky, ...)
add_subdirectory(bake)         # the offline bake of the thesis LUT (Ceres Perez fits)         (sr_bake)
add_subdirectory(shade)        # the shared lighting of objects                                (sr_shade)
add_subdirectory(output)       # EXR / PNG (OCIO) writers, fps.csv, run.json                   (sr_output)
add_subdirectory(render)       # frame plan, ray cast -> shade -> write, the sequence          (sr_render)
add_subdirectory(compare)      # CIELAB, CIEDE2000, image diffs, false colour                  (sr_compare)
add_subdirectory(fit)          # fit-atmosphere: the solver's atmosphere fitted to measured skies (sr_fit)
add_subdirectory(bench_suite)  # `skyrender bench`: speed against error                        (sr_bench_suite)
