# A program outside the edmc tree, built only against an installed edmc (find_package), as a
# user's would be. tests/install/run_consumer.cmake configures it with CMAKE_PREFIX_PATH=PREFIX.
cmake_minimum_required(VERSION 3.16)
project(edmc_consumer LANGUAGES CXX)
find_package(edmc 0.1 REQUIRED)
add_executable(edmc_consumer consumer.cpp)
target_link_libraries(edmc_consumer PRIVATE edmc::codec)
