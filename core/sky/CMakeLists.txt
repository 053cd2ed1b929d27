# The atmosphere models, one tree: the interface every model implements (atmosphere_model.h),
# each family in its folder, and the one registry (model_registry: name -> factory, help text,
# settings) that the command line, the scene loader, `info` and the tests read.
add_subdirectory(analytic)     # hoffman-preetham, nielsen, preetham and their shared physics (sr_sky_analytic)
add_subdirectory(reference)    # `reference`: the spectral solver as a model                   (sr_sky_reference)
add_subdirectory(perez_lut)    # `thesis`: the Perez-parameter LUT model                       (sr_perez_lut)
add_subdirectory(precomputed)  # `precomputed`: the reference's rays in Bruneton's tables      (sr_sky_precomputed)

# sr_sky: `none` and the registry. The registry also bakes a missing LUT when a scene asks
# (model.lut.bake_if_missing), hence sr_bake.
add_library(sr_sky STATIC none_model.cpp model_registry.cpp)
target_link_libraries(sr_sky PUBLIC sr_sky_analytic sr_sky_reference sr_sky_precomputed sr_perez_lut sr_scene sr_common
                      PRIVATE sr_bake skyrender_warnings)
# Where the shipped data (configs/) is found when SKYRENDER_DATA_DIR is not set: the source tree
# this binary was built from (a build-time fact, not a path written in the repo).
target_compile_definitions(sr_sky PRIVATE SKYRENDER_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs")
target_compile_options(sr_sky PRIVATE ${SKYRENDER_KERNEL_OPTIONS})
