# The Scene value (scene.h: everything a render needs, validated by core/config/), the camera and
# the flight path (sr_scene).
add_library(sr_scene STATIC scene.cpp camera.cpp flight_path.cpp limits.cpp)
target_link_libraries(sr_scene PUBLIC sr_terrain sr_common glm::glm PRIVATE skyrender_warnings)
