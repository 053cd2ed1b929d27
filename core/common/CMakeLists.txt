add_library(sr_common STATIC atomic_file.cpp binary_file_reader.cpp file_lock.cpp text.cpp)
target_link_libraries(sr_common PUBLIC glm::glm PRIVATE skyrender_warnings)
