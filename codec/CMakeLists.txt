# edmc_codec: the codec library. No GL, GLFW or ImGui here; usable on its own.
file(GLOB_RECURSE EDMC_CODEC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(edmc_codec STATIC ${EDMC_CODEC_SOURCES})
target_include_directories(edmc_codec PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(edmc_codec
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE edmc_warnings draco::draco TBB::tbb meshoptimizer::meshoptimizer)

# The dependency rule (codec/layering.cmake, docs/architecture.md): checked before every build of
# the library, so an include from a higher block fails the build.
file(GLOB_RECURSE EDMC_CODEC_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/layering.stamp
  COMMAND ${CMAKE_COMMAND} -DCODEC_DIR=${CMAKE_CURRENT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layering.cmake
  COMMAND ${CMAKE_COMMAND} -E touch ${CMAKE_CURRENT_BINARY_DIR}/layering.stamp
  DEPENDS ${EDMC_CODEC_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/layering.cmake
  COMMENT "Checking the codec/ dependency rule")
add_custom_target(edmc_codec_layering DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/layering.stamp)
add_dependencies(edmc_codec edmc_codec_layering)
