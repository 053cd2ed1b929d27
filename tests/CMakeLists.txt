# Tests: one GoogleTest executable per area. Labels: "slow" marks physics checks that take more
# than a few seconds (they stay in CI's Release suite; `ctest -LE slow` skips them locally);
# "heavy" marks fast-enough physics checks whose cost under the sanitizers is the full-resolution
# spectral solver (CI runs them in the Release suite only).
include(GoogleTest)

# skyrender_add_gtest(NAME SOURCES a.cpp b.cpp LIBS sr_x sr_y [DEFINITIONS X=1] [LABELS slow] [TIMEOUT s])
function(skyrender_add_gtest name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS;DEFINITIONS" ${ARGN})
  # The sanitizer build (scripts/test-sanitize.sh) runs neither the `slow` physics checks nor the
  # `heavy` ones (physics at full table resolution, whose code the lighter tests run under the
  # sanitizers too): it does not build them either, which keeps CI within its time on slow CPUs.
  if(SKYRENDER_SANITIZE AND ("slow" IN_LIST ARG_LABELS OR "heavy" IN_LIST ARG_LABELS))
    return()
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main skyrender_warnings)
  target_compile_definitions(${name} PRIVATE SKYRENDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             SKYRENDER_BINARY="$<TARGET_FILE:skyrender>" ${ARG_DEFINITIONS})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  # Sanitized code runs 5-10 times slower (the reference solver's tables most of all): the same
  # tests get three times the time, so that a loaded CI machine does not turn a pass into a
  # timeout (Determinism took 501 s of 600 under ASan with another job running).
  if(SKYRENDER_SANITIZE)
    math(EXPR ARG_TIMEOUT "${ARG_TIMEOUT} * 3")
    # Tests may leave to the Release suite what costs minutes under the sanitizers and adds no
    # code path there (the full-resolution reference tables): SKYRENDER_SANITIZED says so.
    target_compile_definitions(${name} PRIVATE SKYRENDER_SANITIZED=1)
  endif()
  # An empty LABELS value would swallow the next property name (the tests got the label
  # "TIMEOUT" and no timeout): add LABELS only when there are labels.
  set(_props TIMEOUT ${ARG_TIMEOUT})
  if(ARG_LABELS)
    list(APPEND _props LABELS "${ARG_LABELS}")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${_props})
endfunction()

# One folder per area of the code, mirroring core/ (and raytrace/, cli/), then the end-to-end ones.
foreach(_area common spectral atmosphere radiative terrain raytrace scene config measured fit sky bake shade render output compare
        bench_suite cli pipeline golden bad-inputs fuzz farm)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_area}/CMakeLists.txt)
    add_subdirectory(${_area})
  endif()
endforeach()
