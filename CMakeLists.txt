cmake_minimum_required(VERSION 3.22)
project(railcar VERSION 0.1.0 LANGUAGES CXX)

# Freight-car dynamics simulator: the 27-DOF box car of the 1977 IIT/DOT report.
# Dependencies come from Debian 12 packages only (tools/install-deps.sh).

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)
find_package(Simbody REQUIRED)   # the Simbody engine (src/simbody/, docs/simbody.md)
# FFTW 3 (Debian libfftw3-dev): spectra and PSD (src/analysis/Spectrum.cpp)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# ---- the library (docs/library.md): everything in src/ except the commands (src/app/); its
# public API is include/railcar/. Installed and exported as railcar::railcar (librailcar.a).
file(GLOB_RECURSE RAILCAR_LIB_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
list(FILTER RAILCAR_LIB_SOURCES EXCLUDE REGEX ".*/src/app/.*")
add_library(railcar_library STATIC ${RAILCAR_LIB_SOURCES})
add_library(railcar::railcar ALIAS railcar_library)
# Position independent, so that shared objects (the Python module, another project's plugin)
# can link it; -fno-semantic-interposition keeps the calls inside the library as fast as without.
set_target_properties(railcar_library PROPERTIES OUTPUT_NAME railcar EXPORT_NAME railcar
  POSITION_INDEPENDENT_CODE ON)
target_compile_options(railcar_library PRIVATE -fno-semantic-interposition)
# In the build tree the internal headers (src/) are public and include/ is added by the targets
# that use the public API (src/api/, src/app/, tests/api/); installed, both are public.
target_include_directories(railcar_library PRIVATE ${PROJECT_SOURCE_DIR}/include
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/railcar/detail>)
# Public: what the installed headers include (Eigen, nlohmann/json) and need at link time. The
# rest is private, i.e. link-only for users of the static library: in particular Simbody's
# headers never reach them (below).
target_link_libraries(railcar_library PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE yaml-cpp PkgConfig::FFTW3 ${Simbody_LIBRARIES} ${CMAKE_DL_LIBS})
find_package(Ceres REQUIRED)   # least squares of `railcar calibrate` (src/validation/Calibration.cpp)
target_link_libraries(railcar_library PRIVATE Ceres::ceres)
# Simbody 3.7's Xml.h uses std::iterator, deprecated in C++17.
target_compile_options(railcar_library PUBLIC -Wno-deprecated-declarations)
# Debian's Simbody 3.7 is built without NDEBUG; the inline code of its headers must match
# (with NDEBUG the State's cache bookkeeping crashes): every file that includes Simbody's
# headers (src/simbody/, tests/simbody/ only) is compiled with -UNDEBUG (docs/simbody.md). No
# public or installed header includes Simbody's, so users of the library need no such flag.
file(GLOB_RECURSE RAILCAR_SIMBODY_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/simbody/*.cpp)
set_source_files_properties(${RAILCAR_SIMBODY_SOURCES} PROPERTIES COMPILE_OPTIONS "-UNDEBUG")
target_compile_options(railcar_library PRIVATE -Wall -Wextra -Wpedantic)
target_compile_definitions(railcar_library PUBLIC RAILCAR_VERSION="${PROJECT_VERSION}")

# The data files (models/, tools/plot.py) are found relative to the binary (src/core/DataDirectory.h):
# PREFIX/share/railcar once installed, BUILD/share/railcar here, whose entries link to the source tree.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/railcar)
foreach(entry models tools)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${entry} ${PROJECT_BINARY_DIR}/share/railcar/${entry} SYMBOLIC)
endforeach()

# ---- the commands (src/app/, CLI11) and the command-line program
file(GLOB_RECURSE RAILCAR_APP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/app/*.cpp)
list(FILTER RAILCAR_APP_SOURCES EXCLUDE REGEX ".*/src/app/main\\.cpp$")
add_library(railcar_app STATIC ${RAILCAR_APP_SOURCES})
set_target_properties(railcar_app PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(railcar_app PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(railcar_app PUBLIC railcar_library CLI11::CLI11)
target_compile_options(railcar_app PRIVATE -Wall -Wextra -Wpedantic)
add_executable(railcar ${PROJECT_SOURCE_DIR}/src/app/main.cpp)
target_link_libraries(railcar PRIVATE railcar_app)
target_compile_options(railcar PRIVATE -Wall -Wextra)

# The name the tests and the Python module link in this build: the library and the commands.
add_library(railcar_core INTERFACE)
target_link_libraries(railcar_core INTERFACE railcar_library railcar_app)

# ---- install (docs/library.md): library, headers, program, data files, CMake package
install(TARGETS railcar_library EXPORT railcarTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS railcar RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/railcar DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The internal headers the public ones include, below include/railcar/detail/ (not Simbody's
# engine, not the commands).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/railcar/detail
  FILES_MATCHING PATTERN "*.h" PATTERN "simbody" EXCLUDE PATTERN "app" EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models DESTINATION ${CMAKE_INSTALL_DATADIR}/railcar)
install(FILES ${PROJECT_SOURCE_DIR}/tools/plot.py DESTINATION ${CMAKE_INSTALL_DATADIR}/railcar/tools)
install(EXPORT railcarTargets NAMESPACE railcar:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/railcar)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/railcarConfig.cmake.in
  ${PROJECT_BINARY_DIR}/railcarConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/railcar)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/railcarConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/railcarConfig.cmake ${PROJECT_BINARY_DIR}/railcarConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/railcar)

# ---- tests (GoogleTest) and benchmarks (Google Benchmark, not run by ctest)
include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
  file(GLOB RAILCAR_SIMBODY_TESTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/simbody/*.cpp)
  set_source_files_properties(${RAILCAR_SIMBODY_TESTS} DIRECTORY tests PROPERTIES COMPILE_OPTIONS "-UNDEBUG")
endif()

# ---- the Python module `import railcar` (python/, docs/python.md), when pybind11 is found
option(RAILCAR_PYTHON "Build the Python module (needs pybind11)" ON)
if(RAILCAR_PYTHON)
  add_subdirectory(python)
endif()
