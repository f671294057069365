# Pieces both front ends share: flag parsing, encoder flags, exit codes.
file(GLOB EDMC_APP_COMMON CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/common/*.cpp)
add_library(edmc_app_common STATIC ${EDMC_APP_COMMON})
target_link_libraries(edmc_app_common PUBLIC edmc_codec PRIVATE edmc_warnings)

# edmc: the command-line tool.
file(GLOB EDMC_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(edmc ${EDMC_CLI_SOURCES})
find_package(nlohmann_json 3.10 REQUIRED)  # the JSON reports (header-only)
target_link_libraries(edmc PRIVATE edmc_app_common edmc_codec edmc_warnings nlohmann_json::nlohmann_json)

if(EDMC_BUILD_STUDIO)
  add_subdirectory(studio)
endif()

# `cmake --install`: the programs (they link the static library, so they need nothing of edmc's).
# Components Programs and Studio (cmake/install.cmake lists them): a library install brings neither.
install(TARGETS edmc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT Programs)
if(EDMC_BUILD_STUDIO)
  install(TARGETS edmc-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT Studio)
endif()
