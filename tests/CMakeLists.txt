find_package(GTest REQUIRED)
include(GoogleTest)

# Shared helpers for tests: generated meshes and sequences, data locations.
file(GLOB EDMC_TEST_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
list(APPEND EDMC_TEST_SUPPORT ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/stream_reseal.cpp)  # the fuzz mutator, tested
add_library(edmc_test_support STATIC ${EDMC_TEST_SUPPORT})
target_link_libraries(edmc_test_support PUBLIC edmc_codec GTest::gtest PRIVATE edmc_warnings)
target_include_directories(edmc_test_support PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_definitions(edmc_test_support PUBLIC
  EDMC_SHARED_DATA_DIR="${EDMC_SHARED_DATA_DIR}"
  EDMC_ASSETS_DIR="${EDMC_ASSETS_DIR}"
  EDMC_FIXTURES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fixtures"
  EDMC_FUZZ_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus"
  EDMC_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)

# One executable per tests/<group>/test_*.cpp, each test discovered by ctest.
function(edmc_add_test_group group)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${group}/test_*.cpp)
  foreach(src ${sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE edmc_test_support ${ARGN} GTest::gtest_main edmc_warnings)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 900 LABELS ${group})
  endforeach()
endfunction()

edmc_add_test_group(codec)
edmc_add_test_group(cli)
# CLI tests run the real binary.
file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_*.cpp)
foreach(src ${cli_tests})
  get_filename_component(name ${src} NAME_WE)
  target_compile_definitions(${name} PRIVATE EDMC_CLI_PATH="$<TARGET_FILE:edmc>")
  add_dependencies(${name} edmc)
endforeach()
# `edmc decode --format glb` under the Khronos glTF-Validator (label export; node + npm, else
# skipped): tests/export/gltf_validator.sh installs the validator into the build tree.
add_test(NAME Export.GltfValidator
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/export/gltf_validator.sh $<TARGET_FILE:edmc> ${EDMC_ASSETS_DIR}/cesiumman
                 ${CMAKE_CURRENT_BINARY_DIR}/tmp/gltf_validator)
set_tests_properties(Export.GltfValidator PROPERTIES LABELS "export;cli" TIMEOUT 600 SKIP_RETURN_CODE 77)
if(EDMC_BUILD_STUDIO)
  edmc_add_test_group(studio edmc_studio_core)
  edmc_add_test_group(render edmc_render)
  # The studio test that runs the real binary (in a window under xvfb-run, and headless).
  target_compile_definitions(test_studio_binary PRIVATE EDMC_STUDIO_PATH="$<TARGET_FILE:edmc-studio>")
  add_dependencies(test_studio_binary edmc-studio)
endif()

# The codec/ dependency rule: the real tree passes, and a tree with violations fails, naming them.
add_test(NAME CodecLayering.CodecTreePasses
         COMMAND ${CMAKE_COMMAND} -DCODEC_DIR=${CMAKE_SOURCE_DIR}/codec -P ${CMAKE_SOURCE_DIR}/codec/layering.cmake)
add_test(NAME CodecLayering.UpwardAndGlIncludesFail
         COMMAND ${CMAKE_COMMAND} -DCODEC_DIR=${CMAKE_CURRENT_SOURCE_DIR}/layering/bad_codec
                 -P ${CMAKE_SOURCE_DIR}/codec/layering.cmake)
set_tests_properties(CodecLayering.UpwardAndGlIncludesFail PROPERTIES
  PASS_REGULAR_EXPRESSION "core/gl.h: front-end or GL include.*geometry/upward.h: geometry \\(level 1\\) includes top \\(level 5\\)")
set_tests_properties(CodecLayering.CodecTreePasses CodecLayering.UpwardAndGlIncludesFail PROPERTIES LABELS codec)

# Scratch folders outside the source and build trees: one of its own under /tmp per build tree.
string(MD5 EDMC_BUILD_ID ${CMAKE_BINARY_DIR})
string(SUBSTRING ${EDMC_BUILD_ID} 0 12 EDMC_BUILD_ID)

# The Python package against the CLI (label python): pip-installed into a fresh venv outside the
# trees (tests/python/run_installed.sh), then pytest with the interpreter it was built for.
if(TARGET edmc_python)
  add_test(NAME Python.Pytest
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/run_installed.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                   /tmp/edmc-python-test-${EDMC_BUILD_ID} ${EDMC_PYTHON_EXECUTABLE})
  # RESOURCE_LOCK: it runs `cmake --build` on this tree, the install tests `cmake --install` from
  # it; side by side under ctest -j the install once read a file the build was rewriting.
  set_tests_properties(Python.Pytest PROPERTIES LABELS python TIMEOUT 900 RESOURCE_LOCK edmc_build_tree ENVIRONMENT
    "PYTHONDONTWRITEBYTECODE=1;EDMC_CLI=$<TARGET_FILE:edmc>;EDMC_ASSETS=${EDMC_ASSETS_DIR};EDMC_SHARED_DATA=${EDMC_SHARED_DATA_DIR}")
endif()

# The installed library from a consumer outside the tree, shared and static (label install;
# tests/install/run_consumer.cmake): dancer when ../shared/data has it, else CesiumMan.
if(EXISTS ${EDMC_SHARED_DATA_DIR}/tvm/dancer)
  set(EDMC_INSTALL_TEST_INPUT ${EDMC_SHARED_DATA_DIR}/tvm/dancer)
else()
  set(EDMC_INSTALL_TEST_INPUT ${EDMC_ASSETS_DIR}/cesiumman)
endif()
foreach(kind Shared Static)
  if(kind STREQUAL "Shared" AND NOT EDMC_BUILD_SHARED)
    continue()
  endif()
  string(TOLOWER ${kind} lower)
  add_test(NAME Install.Consumer${kind}
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                   -DWORK=/tmp/edmc-install-test-${EDMC_BUILD_ID}-${lower} -DINPUT=${EDMC_INSTALL_TEST_INPUT}
                   -DSTATIC=$<STREQUAL:${kind},Static> -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run_consumer.cmake)
  set_tests_properties(Install.Consumer${kind} PROPERTIES LABELS install TIMEOUT 900 RESOURCE_LOCK edmc_build_tree)
endforeach()
