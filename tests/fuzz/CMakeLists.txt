# tests/fuzz/: libFuzzer targets of the readers of user input (docs/fuzzing.md). Built only
# with CHAINSCOPE_FUZZ=ON (the `fuzz` preset); run them with scripts/fuzz.sh.
#
# Only the sim/ sources the readers are made of are built (instrumented through
# chainscope_options), not the simulator, so the fuzz build stays small.
add_library(chainscope_fuzz_readers STATIC
  ${PROJECT_SOURCE_DIR}/sim/scene_loader.cpp
  ${PROJECT_SOURCE_DIR}/sim/scene.cpp
  ${PROJECT_SOURCE_DIR}/sim/scene_schema.cpp
  ${PROJECT_SOURCE_DIR}/sim/scene_key.cpp
  ${PROJECT_SOURCE_DIR}/sim/scene_checks.cpp
  ${PROJECT_SOURCE_DIR}/sim/scene_to_toml.cpp
  ${PROJECT_SOURCE_DIR}/sim/toml_text.cpp
  ${PROJECT_SOURCE_DIR}/sim/closest_key.cpp
  ${PROJECT_SOURCE_DIR}/sim/grain_file.cpp
  ${PROJECT_SOURCE_DIR}/sim/run_reader.cpp
  ${PROJECT_SOURCE_DIR}/sim/frame.cpp)
target_include_directories(chainscope_fuzz_readers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(chainscope_fuzz_readers
  PUBLIC chainscope_options Eigen3::Eigen tomlplusplus::tomlplusplus fmt::fmt hdf5::hdf5)

foreach(target fuzz_scene_loader fuzz_grain_file fuzz_run_reader)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE chainscope_fuzz_readers)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
