# `cmake --install build --prefix PREFIX`: the libraries, the public headers, a CMake package and
# pkg-config files (the programs are installed by app/CMakeLists.txt, the Python module by
# python/CMakeLists.txt). A consumer writes
#     find_package(edmc 0.1 REQUIRED)   target_link_libraries(app PRIVATE edmc::codec)
# and gets the shared library, or the static one with -DEDMC_USE_STATIC_LIBS=ON (then the
# package finds draco, TBB, meshoptimizer and Embree for it). tests/install/ builds such a consumer.
#
# Components (`cmake --install build --component NAME`), so a library install brings no program:
#   Library      libedmc_codec.so.MAJOR.MINOR and libedmc_codec.a
#   Development  the headers, the CMake package, the pkg-config files, the .so namelink
#   Programs     edmc (the CLI)          Studio  edmc-studio (GL)          Python  the module
include(CMakePackageConfigHelpers)

set(EDMC_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/edmc)
set(EDMC_LIBRARY_TARGETS edmc_codec)
if(EDMC_BUILD_SHARED)
  list(APPEND EDMC_LIBRARY_TARGETS edmc_codec_shared)
endif()
install(TARGETS ${EDMC_LIBRARY_TARGETS} EXPORT edmcTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT Library
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT Library NAMELINK_COMPONENT Development
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/include/edmc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT Development
  FILES_MATCHING PATTERN "*.h")
install(FILES ${CMAKE_BINARY_DIR}/include/edmc/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/edmc
  COMPONENT Development)
install(EXPORT edmcTargets NAMESPACE edmc:: DESTINATION ${EDMC_CMAKE_DIR} COMPONENT Development)

configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/edmcConfig.cmake.in ${CMAKE_BINARY_DIR}/cmake/edmcConfig.cmake
  INSTALL_DESTINATION ${EDMC_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/cmake/edmcConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/cmake/edmcConfig.cmake ${CMAKE_BINARY_DIR}/cmake/edmcConfigVersion.cmake
  DESTINATION ${EDMC_CMAKE_DIR} COMPONENT Development)

# pkg-config: edmc (the shared library; the archive when no .so is built) and edmc-static (the
# archive and what it needs). One .pc cannot offer both: its Libs come first under --static too,
# and with both files present the linker takes -ledmc_codec as the .so. Relocatable: the prefix
# is found from the .pc file's own place, so `--prefix` at install time works.
file(RELATIVE_PATH EDMC_PC_TO_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
foreach(pc edmc edmc-static)
  configure_file(${CMAKE_SOURCE_DIR}/cmake/${pc}.pc.in ${CMAKE_BINARY_DIR}/cmake/${pc}.pc @ONLY)
  install(FILES ${CMAKE_BINARY_DIR}/cmake/${pc}.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT Development)
endforeach()
