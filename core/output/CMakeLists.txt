# The shipped OCIO config is embedded in the binary: users have the executable, not the repo.
file(READ ${PROJECT_SOURCE_DIR}/configs/ocio/config.ocio _ocio_text)
set(_ocio_cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_ocio_config.cpp)
file(CONFIGURE OUTPUT ${_ocio_cpp} CONTENT
"// Generated from configs/ocio/config.ocio by core/output/CMakeLists.txt. Do not edit.
#include \"core/output/display_encoder.h\"
namespace skyrender {
const std::string& embedded_ocio_config() {
  static const std::string text = R\"skyrender_ocio(@_ocio_text@)skyrender_ocio\";
  return text;
}
}  // namespace skyrender
" @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/configs/ocio/config.ocio)

# The display table's eight-lane look-up: AVX2 where the build has it (top CMakeLists.txt).
set_source_files_properties(display_table_lanes.cpp PROPERTIES COMPILE_OPTIONS "${SKYRENDER_KERNEL_OPTIONS}")
add_library(sr_output STATIC image_writers.cpp exr_encoder.cpp deflate_encoder.cpp half_conversion.cpp png_writer.cpp display_encoder.cpp display_table_lanes.cpp run_log.cpp ${_ocio_cpp})
target_link_libraries(sr_output PUBLIC sr_common OpenImageIO::OpenImageIO OpenColorIO::OpenColorIO TBB::tbb
                      PRIVATE PkgConfig::LIBDEFLATE skyrender_warnings)
