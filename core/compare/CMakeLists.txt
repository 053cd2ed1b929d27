# Image comparison: CIELAB, CIEDE2000, frame diffs (image_diff), false-colour maps
# (false_colour) and the CIEDE2000 image of a diff (de2000_image): `skyrender diff`, golden
# frames, `bench`.
add_library(sr_compare STATIC cielab.cpp ciede2000.cpp image_diff.cpp false_colour.cpp de2000_image.cpp)
target_link_libraries(sr_compare PUBLIC sr_common TBB::tbb PRIVATE sr_output OpenImageIO::OpenImageIO OpenColorIO::OpenColorIO
                      skyrender_warnings)
