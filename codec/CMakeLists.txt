# edmc_codec: the codec library. No GL, GLFW or ImGui here; usable on its own.
file(GLOB EDMC_CODEC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(edmc_codec STATIC ${EDMC_CODEC_SOURCES})
target_include_directories(edmc_codec PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(edmc_codec
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE edmc_warnings draco::draco tinyobjloader::tinyobjloader)
