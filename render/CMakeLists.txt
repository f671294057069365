# edmc_render: draws meshes given as plain arrays (no codec types, no ImGui).
# GL entry points come from glvnd's libOpenGL, so the same code runs in a GLX window (GLFW) and
# in an EGL surfaceless context (headless tests, the studio's headless mode).
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(glm REQUIRED)
find_package(PkgConfig REQUIRED)
# Debian's libstb ships the compiled implementations (stbi_write_png, stbi_load), so no .cpp
# defines STB_*_IMPLEMENTATION here.
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

# Shaders are embedded at build time: every file in shaders/ becomes a string in a generated .cpp,
# regenerated whenever a shader (or the embedding script) changes.
file(GLOB EDMC_SHADER_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/shaders/*)
set(EDMC_EMBEDDED_SHADERS_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
add_custom_command(
  OUTPUT ${EDMC_EMBEDDED_SHADERS_CPP}
  COMMAND ${CMAKE_COMMAND} "-DOUTPUT=${EDMC_EMBEDDED_SHADERS_CPP}" "-DINPUTS=${EDMC_SHADER_FILES}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${EDMC_SHADER_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding shaders/ into embedded_shaders.cpp"
  VERBATIM)

file(GLOB EDMC_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(edmc_render STATIC ${EDMC_RENDER_SOURCES} ${EDMC_EMBEDDED_SHADERS_CPP})
target_include_directories(edmc_render PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_definitions(edmc_render PRIVATE GL_GLEXT_PROTOTYPES=1)
target_link_libraries(edmc_render
  PUBLIC glm::glm OpenGL::OpenGL OpenGL::EGL
  PRIVATE edmc_warnings PkgConfig::STB)
