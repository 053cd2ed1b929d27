add_library(sr_common STATIC atomic_file.cpp text.cpp)
target_link_libraries(sr_common PUBLIC glm::glm PRIVATE skyrender_warnings)
