# libFuzzer targets of railcar's file parsers (docs/reliability.md "Fuzzing"), a project of its
# own: built with clang-14 (Debian clang-14, libfuzzer-14-dev) and -fsanitize=fuzzer,address,
# undefined,float-cast-overflow from the few sources the parsers need, not the whole library.
#   cmake -S tests/fuzz -B build/fuzz -DCMAKE_CXX_COMPILER=clang++-14 && cmake --build build/fuzz
# tests/fuzz/run.sh builds and runs them (the ctest test fuzz_parsers).
cmake_minimum_required(VERSION 3.22)
project(railcar_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
find_package(yaml-cpp REQUIRED)
get_filename_component(RAILCAR_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
set(SANITIZE -fsanitize=fuzzer,address,undefined,float-cast-overflow -fno-sanitize-recover=all)
set(PARSER_SOURCES
  ${RAILCAR_ROOT}/src/core/DataDirectory.cpp
  ${RAILCAR_ROOT}/src/core/InputSpelling.cpp
  ${RAILCAR_ROOT}/src/core/YamlReader.cpp
  ${RAILCAR_ROOT}/src/model/VehicleLoader.cpp
  ${RAILCAR_ROOT}/src/scenario/ScenarioLoader.cpp
  ${RAILCAR_ROOT}/src/scenario/FreightElements.cpp
  ${RAILCAR_ROOT}/src/track/TrackSpecLoader.cpp
  ${RAILCAR_ROOT}/src/track/GeometryFile.cpp
  ${RAILCAR_ROOT}/src/analysis/TestSpecPsd.cpp
  ${RAILCAR_ROOT}/src/output/CsvWriter.cpp
  ${RAILCAR_ROOT}/src/output/TimeSeries.cpp)
add_library(railcar_parsers STATIC ${PARSER_SOURCES})
target_include_directories(railcar_parsers PUBLIC ${RAILCAR_ROOT}/src)
target_link_libraries(railcar_parsers PUBLIC yaml-cpp ${CMAKE_DL_LIBS})
target_compile_options(railcar_parsers PUBLIC -fsanitize=fuzzer-no-link,address,undefined,float-cast-overflow
  -fno-sanitize-recover=all -Wno-deprecated-declarations)
foreach(target vehicle scenario csv track geometry testspec)
  string(TOUPPER ${target} upper)
  add_executable(fuzz_${target} FuzzTargets.cpp)
  target_compile_definitions(fuzz_${target} PRIVATE FUZZ_TARGET_${upper}
    RAILCAR_FUZZ_MODELS="${RAILCAR_ROOT}/models")
  target_compile_options(fuzz_${target} PRIVATE ${SANITIZE})
  target_link_options(fuzz_${target} PRIVATE ${SANITIZE})
  target_link_libraries(fuzz_${target} PRIVATE railcar_parsers)
endforeach()
