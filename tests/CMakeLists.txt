# Tests: one GoogleTest executable per area. Every test runs in one of two builds
# (scripts/test.sh): the labels below in the Release build, every other test in the sanitizer
# build (scripts/test-sanitize.sh), which does not build the labelled ones.
#   slow   physics checks that take more than a few seconds (`ctest -LE slow` skips them locally)
#   heavy  fast-enough physics checks whose cost under the sanitizers is the full-resolution solver
#   golden the golden frames: the Release build's bytes, from full-resolution tables
#   farm   the render-farm scripts (tests/farm), which run the Release executable
# A label that sends a test to the Release build only:
set(SKYRENDER_RELEASE_LABELS slow heavy golden farm)
# ... as the ctest label expression scripts/test.sh reads.
list(JOIN SKYRENDER_RELEASE_LABELS "|" _release_label_regex)
file(WRITE ${CMAKE_BINARY_DIR}/release-test-labels "${_release_label_regex}\n")
# SKYRENDER_TEST_MODEL_CACHE (top CMakeLists.txt): the model tables of the tests that use the
# full-resolution tables of an atmosphere: the hard cases, the golden frames, the pipeline tests,
# the shipped LUT against the solver and `precomputed`'s accuracy (several share atmospheres;
# CacheEntryLock makes the first test that needs a table build it while the others wait).
include(GoogleTest)

# skyrender_add_gtest(NAME SOURCES a.cpp b.cpp LIBS sr_x sr_y [DEFINITIONS X=1] [LABELS slow] [TIMEOUT s]
#                     [COST s])
# COST: about how long the longest of its tests runs (seconds, under ctest -j2 on the 2-core 2.6 GHz
# machines of docs/performance.md). ctest -j starts the costliest first; without it a clean build's
# ctest starts them in order, and a long test that starts last runs alone on the last minutes.
# TIMEOUT: 600 s, or five times COST where that is more, so that a CPU 3.3 times slower (the 2.0 GHz
# Xeon of docs/performance.md) with the other ctest job beside it still passes: a timeout is there
# to stop a hung test, not to measure speed.
function(skyrender_add_gtest name)
  cmake_parse_arguments(ARG "" "TIMEOUT;COST" "SOURCES;LIBS;LABELS;DEFINITIONS" ${ARGN})
  # The sanitizer build (scripts/test-sanitize.sh) neither builds nor runs the Release build's
  # tests (physics at full table resolution, whose code the lighter tests run under the
  # sanitizers too), which keeps CI within its time on slow CPUs.
  if(SKYRENDER_SANITIZE)
    foreach(_label IN LISTS ARG_LABELS)
      if(_label IN_LIST SKYRENDER_RELEASE_LABELS)
        return()
      endif()
    endforeach()
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main skyrender_warnings)
  target_compile_definitions(${name} PRIVATE SKYRENDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             SKYRENDER_BINARY="$<TARGET_FILE:skyrender>" ${ARG_DEFINITIONS})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  if(ARG_COST)
    math(EXPR _cost_bound "${ARG_COST} * 5")
    if(_cost_bound GREATER ARG_TIMEOUT)
      set(ARG_TIMEOUT ${_cost_bound})
    endif()
  endif()
  # Sanitized code runs 5-10 times slower (the reference solver's tables most of all): the same
  # tests get three times the time, so that a loaded CI machine does not turn a pass into a
  # timeout (Determinism took 501 s of 600 under ASan with another job running).
  if(SKYRENDER_SANITIZE)
    math(EXPR ARG_TIMEOUT "${ARG_TIMEOUT} * 3")
    # No test skips itself here: what belongs to the Release build has a label there (above), so
    # a skip under the sanitizers would be a check that runs nowhere.
  endif()
  # An empty LABELS value would swallow the next property name (the tests got the label
  # "TIMEOUT" and no timeout): add LABELS only when there are labels.
  set(_props TIMEOUT ${ARG_TIMEOUT})
  if(ARG_LABELS)
    list(APPEND _props LABELS "${ARG_LABELS}")
  endif()
  if(ARG_COST)
    list(APPEND _props COST ${ARG_COST})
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
