# edmc-bench: rate-distortion and speed tables on ../shared/data (reported in docs/results.md).
add_executable(edmc-bench edmc_bench.cpp)
target_link_libraries(edmc-bench PRIVATE edmc_codec edmc_warnings)
target_compile_definitions(edmc-bench PRIVATE EDMC_SHARED_DATA_DIR="${EDMC_SHARED_DATA_DIR}")
