# A project that uses an installed railcar (docs/library.md): find_package(railcar) and the
# target railcar::railcar, nothing else. Built and run by the ctest test library_install_consumer
# (tests/consumer/run.cmake) against a temporary install prefix.
cmake_minimum_required(VERSION 3.22)
project(railcar_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)   # with NDEBUG, unlike Simbody's files inside the library
endif()
find_package(railcar 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE railcar::railcar)
