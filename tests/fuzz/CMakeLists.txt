# tests/fuzz/: libFuzzer targets of the readers of user input (docs/fuzzing.md). Built only
# with CHAINSCOPE_FUZZ=ON (the `fuzz` preset); run them with scripts/fuzz.sh.
#
# They link the libraries of the readers (sim/model, sim/scene, sim/io; instrumented through
# chainscope_options), not the simulator, so the fuzz build stays small.
foreach(target fuzz_scene_loader fuzz_grain_file fuzz_run_reader)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE chainscope_io chainscope_scene chainscope_model hdf5::hdf5)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
