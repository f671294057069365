# `cmake --install build --prefix PREFIX`: the libraries, the public headers, a CMake package and
# a pkg-config file (the programs are installed by app/CMakeLists.txt, the Python module by
# python/CMakeLists.txt). A consumer writes
#     find_package(edmc 0.1 REQUIRED)   target_link_libraries(app PRIVATE edmc::codec)
# and gets the shared library, or the static one with -DEDMC_USE_STATIC_LIBS=ON (then the
# package finds draco, TBB, meshoptimizer and Embree for it). tests/install/ builds such a consumer.
include(CMakePackageConfigHelpers)

set(EDMC_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/edmc)
set(EDMC_LIBRARY_TARGETS edmc_codec)
if(EDMC_BUILD_SHARED)
  list(APPEND EDMC_LIBRARY_TARGETS edmc_codec_shared)
endif()
install(TARGETS ${EDMC_LIBRARY_TARGETS} EXPORT edmcTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} NAMELINK_COMPONENT Development
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/include/edmc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(FILES ${CMAKE_BINARY_DIR}/include/edmc/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/edmc)
install(EXPORT edmcTargets NAMESPACE edmc:: DESTINATION ${EDMC_CMAKE_DIR})

configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/edmcConfig.cmake.in ${CMAKE_BINARY_DIR}/cmake/edmcConfig.cmake
  INSTALL_DESTINATION ${EDMC_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/cmake/edmcConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/cmake/edmcConfig.cmake ${CMAKE_BINARY_DIR}/cmake/edmcConfigVersion.cmake
  DESTINATION ${EDMC_CMAKE_DIR})

# Relocatable: the prefix is found from the .pc file's own place, so `--prefix` at install time works.
file(RELATIVE_PATH EDMC_PC_TO_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
configure_file(${CMAKE_SOURCE_DIR}/cmake/edmc.pc.in ${CMAKE_BINARY_DIR}/cmake/edmc.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/cmake/edmc.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
