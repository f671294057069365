# edmc-bench: the rate-distortion, speed and memory tables of docs/results.md (on ../shared/data).
file(GLOB EDMC_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM EDMC_BENCH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/render_bench.cpp)
add_executable(edmc-bench ${EDMC_BENCH_SOURCES})
target_link_libraries(edmc-bench PRIVATE edmc_codec edmc_warnings)
target_include_directories(edmc-bench PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(edmc-bench PRIVATE EDMC_SHARED_DATA_DIR="${EDMC_SHARED_DATA_DIR}"
                                              EDMC_CLI_PATH="$<TARGET_FILE:edmc>")
add_dependencies(edmc-bench edmc)
target_link_libraries(edmc-bench PRIVATE embree)  # `edmc-bench closest` builds plain Embree scenes too

# edmc-render-bench: frame time of the studio's three views with software GL (docs/studio.md).
if(EDMC_BUILD_STUDIO)
  add_executable(edmc-render-bench render_bench.cpp)
  target_link_libraries(edmc-render-bench PRIVATE edmc_studio_core edmc_warnings)
endif()
