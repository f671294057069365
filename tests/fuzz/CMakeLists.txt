# libFuzzer harnesses (clang only; EDMC_BUILD_FUZZ=ON). scripts/fuzz.sh configures build-fuzz
# with clang++-14 and EDMC_SANITIZE=address,undefined,fuzzer-no-link, builds these and runs
# each on its corpus (tests/fuzz/corpus/<target>).
foreach(target stream obj ply)
  set(sources fuzz_${target}.cpp)
  if(target STREQUAL "stream")
    list(APPEND sources stream_reseal.cpp)
  endif()
  add_executable(fuzz_${target} ${sources})
  target_link_libraries(fuzz_${target} PRIVATE edmc_codec edmc_warnings)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
