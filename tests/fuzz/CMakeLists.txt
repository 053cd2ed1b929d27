# Fuzzing (issue 5): libFuzzer targets for the scene loader, the LUT parser and the measured sky
# reader, and their replay.
#   * Any compiler: <target>_replay runs every kept input (corpus/<target>/ and the crashes kept in
#     tests/bad-inputs/fuzz-crashes/<target>/) through the target once: ctest fuzz_replay_<target>.
#   * clang with -DSKYRENDER_FUZZ=ON: <target>_fuzzer, the libFuzzer executable
#     (scripts/fuzz.sh SECONDS builds and runs them; docs/pipeline.md, "Fuzzing").
option(SKYRENDER_FUZZ "Build the libFuzzer targets (clang only)" OFF)

set(_fuzz_targets scene_loader lut_file measured_sky)
set(_fuzz_libs_scene_loader sr_config)
set(_fuzz_libs_lut_file sr_perez_lut)
set(_fuzz_libs_measured_sky sr_measured)

foreach(_t ${_fuzz_targets})
  add_executable(${_t}_replay replay_main.cpp ${_t}_fuzzer.cpp)
  target_link_libraries(${_t}_replay PRIVATE ${_fuzz_libs_${_t}} skyrender_warnings)
  add_test(NAME fuzz_replay_${_t}
           COMMAND ${_t}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${_t} ${PROJECT_SOURCE_DIR}/tests/bad-inputs/fuzz-crashes/${_t})
endforeach()

if(SKYRENDER_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SKYRENDER_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  foreach(_t ${_fuzz_targets})
    add_executable(${_t}_fuzzer ${_t}_fuzzer.cpp)
    target_compile_options(${_t}_fuzzer PRIVATE -fsanitize=fuzzer)
    target_link_options(${_t}_fuzzer PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${_t}_fuzzer PRIVATE ${_fuzz_libs_${_t}} skyrender_warnings)
  endforeach()
endif()
