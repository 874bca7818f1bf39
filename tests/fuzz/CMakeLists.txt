# libFuzzer targets, one per loader (build with the `fuzz` preset: clang, -fsanitize=fuzzer).
# tests/fuzz/run.sh runs each briefly on a seed corpus made of the shipped data files.
# The order gives RIDERSIM_FUZZ_LOADER (fuzz_loaders.cpp): keep both in step.
set(loaders vehicle motion scenario segment_table paper_table skeleton posture joints interface population override
    states)
set(index 1)
foreach(loader IN LISTS loaders)
  add_executable(fuzz_${loader} fuzz_loaders.cpp)
  target_compile_definitions(fuzz_${loader} PRIVATE RIDERSIM_FUZZ_LOADER=${index})
  target_link_libraries(fuzz_${loader} PRIVATE ridersim)
  target_link_options(fuzz_${loader} PRIVATE -fsanitize=fuzzer)
  math(EXPR index "${index} + 1")
endforeach()
