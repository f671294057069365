# edmc_codec: the codec library. No GL, GLFW or ImGui here; usable on its own. It carries the
# public API (include/edmc/, implemented in api/) over the codec's internals (codec/).
#
# One set of objects builds both libraries: position-independent, every symbol hidden except
# what include/edmc/ marks EDMC_API (docs/architecture.md, "The library").
#  - edmc_codec (static, libedmc_codec.a): what the CLI, the studio, the benchmarks, the tests
#    and the Python module link; in the build tree it also offers the internal headers.
#  - edmc_codec_shared (libedmc_codec.so.MAJOR.MINOR): exports the API only, so the codec's
#    internals stay private and may change without breaking callers; SOVERSION MAJOR.MINOR
#    (the API may change between 0.x minors).
# Installed, only include/edmc/ goes with them (cmake/edmcConfig.cmake.in, cmake/edmc.pc.in).
file(GLOB_RECURSE EDMC_CODEC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB EDMC_API_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/api/*.cpp)
configure_file(${CMAKE_SOURCE_DIR}/cmake/version.h.in ${CMAKE_BINARY_DIR}/include/edmc/version.h @ONLY)

# Header-only, compiled into the library (nothing for a consumer to link): nlohmann-json (the
# export manifest) and tinygltf (glTF export; its implementation is codec/export/tinygltf_impl.cpp).
find_package(nlohmann_json 3.10 REQUIRED)
find_path(EDMC_TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED DOC "tinygltf's header (Debian: libtinygltf-dev)")

set(EDMC_CODEC_PRIVATE_DEPS draco::draco TBB::tbb meshoptimizer::meshoptimizer embree)
add_library(edmc_codec_objects OBJECT ${EDMC_CODEC_SOURCES} ${EDMC_API_SOURCES})
set_target_properties(edmc_codec_objects PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(edmc_codec_objects PUBLIC
  ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/include ${CMAKE_BINARY_DIR}/include)
target_link_libraries(edmc_codec_objects PUBLIC Eigen3::Eigen Threads::Threads PRIVATE edmc_warnings ${EDMC_CODEC_PRIVATE_DEPS}
                      nlohmann_json::nlohmann_json)
target_include_directories(edmc_codec_objects SYSTEM PRIVATE ${EDMC_TINYGLTF_INCLUDE_DIR})

add_library(edmc_codec STATIC $<TARGET_OBJECTS:edmc_codec_objects>)
target_include_directories(edmc_codec PUBLIC
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}> $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(edmc_codec
  PUBLIC $<BUILD_INTERFACE:Eigen3::Eigen> Threads::Threads
  PRIVATE $<BUILD_INTERFACE:edmc_warnings> ${EDMC_CODEC_PRIVATE_DEPS})
target_compile_features(edmc_codec PUBLIC cxx_std_17)  # what include/edmc/ needs of a consumer
set_target_properties(edmc_codec PROPERTIES EXPORT_NAME codec_static)

if(EDMC_BUILD_SHARED)
  add_library(edmc_codec_shared SHARED $<TARGET_OBJECTS:edmc_codec_objects>)
  target_include_directories(edmc_codec_shared PUBLIC
    $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include> $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(edmc_codec_shared PRIVATE $<BUILD_INTERFACE:edmc_warnings> Threads::Threads ${EDMC_CODEC_PRIVATE_DEPS})
  target_compile_features(edmc_codec_shared PUBLIC cxx_std_17)
  set_target_properties(edmc_codec_shared PROPERTIES
    OUTPUT_NAME edmc_codec EXPORT_NAME codec_shared
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  # Nothing undefined at link time: a missing dependency shows here, not in a consumer.
  target_link_options(edmc_codec_shared PRIVATE -Wl,--no-undefined)
endif()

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
add_dependencies(edmc_codec_objects edmc_codec_layering)
