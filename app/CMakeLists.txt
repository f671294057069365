# edmc: the command-line tool.
file(GLOB EDMC_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(edmc ${EDMC_CLI_SOURCES})
target_link_libraries(edmc PRIVATE edmc_codec edmc_warnings)

if(EDMC_BUILD_STUDIO)
  add_subdirectory(studio)
endif()
