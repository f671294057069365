# edmc-studio: the interactive viewer and encoder GUI (issue 4). Everything except main() is the
# static library edmc_studio_core, which tests/studio links; the executable is main.cpp alone.
find_package(glfw3 3.3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

# A TrueType font for the UI (Debian: fonts-dejavu-core). Without it ImGui's built-in bitmap
# font is used, which works but looks dated.
find_file(EDMC_UI_FONT DejaVuSans.ttf PATHS /usr/share/fonts/truetype/dejavu NO_DEFAULT_PATH)
if(NOT EDMC_UI_FONT)
  set(EDMC_UI_FONT "")
endif()

file(GLOB_RECURSE EDMC_STUDIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM EDMC_STUDIO_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(edmc_studio_core STATIC ${EDMC_STUDIO_SOURCES})
target_include_directories(edmc_studio_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(edmc_studio_core
  PUBLIC edmc_render edmc_app_common edmc_codec PkgConfig::IMGUI glfw Threads::Threads
  PRIVATE edmc_warnings)
target_compile_definitions(edmc_studio_core
  PUBLIC EDMC_DEFAULT_SEQUENCE="${EDMC_ASSETS_DIR}/cesiumman"
  PRIVATE EDMC_UI_FONT="${EDMC_UI_FONT}")

add_executable(edmc-studio main.cpp)
target_link_libraries(edmc-studio PRIVATE edmc_studio_core edmc_warnings)
