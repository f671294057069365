# edmc-bench: rate-distortion and speed tables on ../shared/data (reported in docs/results.md).
add_executable(edmc-bench edmc_bench.cpp)
target_link_libraries(edmc-bench PRIVATE edmc_codec edmc_warnings)
target_compile_definitions(edmc-bench PRIVATE EDMC_SHARED_DATA_DIR="${EDMC_SHARED_DATA_DIR}")

# edmc-render-bench: frame time of the studio's three views with software GL (docs/studio.md).
if(EDMC_BUILD_STUDIO)
  add_executable(edmc-render-bench render_bench.cpp)
  target_link_libraries(edmc-render-bench PRIVATE edmc_studio_core edmc_warnings)
endif()
