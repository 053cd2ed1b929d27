# The pipeline end to end: golden frames, diffs, shards and resume, bad input, hard cases. The
# tests that run the executable find it through SKYRENDER_BINARY.

# Shared by the tests of one build: the models' tables, computed once (tests/CMakeLists.txt).
set(_pipeline_cache ${SKYRENDER_TEST_MODEL_CACHE})
add_library(sr_pipeline_test_support STATIC pipeline_test_support.cpp)
target_compile_definitions(sr_pipeline_test_support PRIVATE SKYRENDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           SKYRENDER_BINARY="$<TARGET_FILE:skyrender>" SKYRENDER_PIPELINE_CACHE_DIR="${_pipeline_cache}"
                           SKYRENDER_PIPELINE_TABLE_DIR="${SKYRENDER_TEST_TABLE_DIR}")
target_link_libraries(sr_pipeline_test_support PRIVATE skyrender_warnings)

skyrender_add_gtest(golden_tests SOURCES golden_test.cpp LIBS sr_pipeline_test_support sr_sky LABELS golden COST 20)
if(TARGET golden_tests)  # not in the sanitizer build (label golden)
  add_dependencies(golden_tests skyrender)
endif()

skyrender_add_gtest(diff_command_tests SOURCES diff_command_test.cpp LIBS sr_pipeline_test_support OpenImageIO::OpenImageIO)
add_dependencies(diff_command_tests skyrender)

skyrender_add_gtest(sequence_tests SOURCES sequence_test.cpp LIBS sr_pipeline_test_support OpenImageIO::OpenImageIO)
add_dependencies(sequence_tests skyrender)

skyrender_add_gtest(bad_input_tests SOURCES bad_input_test.cpp LIBS sr_pipeline_test_support)
add_dependencies(bad_input_tests skyrender)

skyrender_add_gtest(hard_cases_tests SOURCES hard_cases_test.cpp LIBS sr_pipeline_test_support sr_sky
                    DEFINITIONS SKYRENDER_HARD_CASES_SLOW=0)
# The table models build their tables for the grid's two turbidities (~180 s of one core each).
skyrender_add_gtest(hard_cases_slow_tests SOURCES hard_cases_test.cpp LIBS sr_pipeline_test_support sr_sky LABELS slow
                    DEFINITIONS SKYRENDER_HARD_CASES_SLOW=1 TIMEOUT 1500 COST 180)

# EXR AOV layers (--aovs): the executable's files against a FrameRenderer's ray cast of the frame.
skyrender_add_gtest(aov_tests SOURCES aov_test.cpp LIBS sr_pipeline_test_support sr_render OpenImageIO::OpenImageIO)
add_dependencies(aov_tests skyrender)
