# The strict YAML reader and the scene loader: YAML -> a validated Scene (sr_config). Model names
# are checked against the one registry (core/sky/model_registry.h).
add_library(sr_config STATIC yaml_reader.cpp atmosphere_block.cpp scene_loader.cpp)
target_link_libraries(sr_config PUBLIC sr_scene sr_common yaml-cpp glm::glm PRIVATE sr_atmosphere sr_sky skyrender_warnings)
