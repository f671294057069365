# The Python module (docs/python.md): pybind11 from Debian, built for /usr/bin/python3, the
# interpreter python3-dev and python3-numpy belong to (the first python3 on PATH may be another:
# docs/platform-facts). In the build tree the package is build/python/edmc, so
#     PYTHONPATH=build/python /usr/bin/python3 -c "import edmc"
# works; `cmake --install --component Python` puts it in PREFIX/lib/python3/dist-packages/edmc
# (Debian's layout: with --prefix /usr that is where /usr/bin/python3 looks). For a venv, pip
# installs it (pyproject.toml, setup.py: setuptools builds this target and copies the module).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG)
if(NOT pybind11_FOUND OR NOT Python_FOUND)
  message(WARNING "pybind11 or the Python headers are missing (scripts/setup.sh installs them): no Python module")
  return()
endif()

set(EDMC_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/edmc)
pybind11_add_module(edmc_python MODULE edmc_module.cpp)
set_target_properties(edmc_python PROPERTIES OUTPUT_NAME _edmc LIBRARY_OUTPUT_DIRECTORY ${EDMC_PYTHON_DIR})
# The static library's objects are position-independent with hidden symbols: the module carries
# the codec inside and exports nothing else.
target_link_libraries(edmc_python PRIVATE edmc_codec edmc_warnings)
# Copied at configure time; an edit of __init__.py re-runs the configure step on the next build.
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/edmc/__init__.py ${EDMC_PYTHON_DIR}/__init__.py COPYONLY)
set(EDMC_PYTHON_EXECUTABLE ${Python_EXECUTABLE} PARENT_SCOPE)

install(TARGETS edmc_python LIBRARY DESTINATION lib/python3/dist-packages/edmc COMPONENT Python)
install(FILES edmc/__init__.py DESTINATION lib/python3/dist-packages/edmc COMPONENT Python)
