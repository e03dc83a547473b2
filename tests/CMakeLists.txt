find_package(GTest REQUIRED)
include(GoogleTest)

# tests/ mirrors src/: one folder per src/ folder.
file(GLOB_RECURSE RAILCAR_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(railcar_tests ${RAILCAR_TEST_SOURCES})
target_link_libraries(railcar_tests PRIVATE railcar_core GTest::gtest GTest::gtest_main)
# tests/simbody/ include Simbody's headers and tests/validation/ Ceres', which the library keeps
# to itself; tests/api/ the public API (include/railcar/)
target_link_libraries(railcar_tests PRIVATE ${Simbody_LIBRARIES} Ceres::ceres)
file(GLOB RAILCAR_API_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/api/*.cpp)
set_source_files_properties(${RAILCAR_API_TESTS} PROPERTIES INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}/include)
target_include_directories(railcar_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_BINARY_DIR}/generated)
# Paths of the source tree and of the railcar binary, as a generated header (support/TestPaths.h)
# rather than compile definitions, so that compile commands do not name the checkout.
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/TestPaths.h CONTENT
"#pragma once
#define RAILCAR_SOURCE_DIR \"${PROJECT_SOURCE_DIR}\"
#define RAILCAR_BINARY \"$<TARGET_FILE:railcar>\"
")
add_dependencies(railcar_tests railcar)
gtest_discover_tests(railcar_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

# The generated closed-form code must match what the committed generator produces.
find_package(Python3 COMPONENTS Interpreter)
add_test(NAME closedform_generated_code_is_up_to_date
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/derive_closedform.py --check
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# ... and the compiled engine's generated kinematics (tools/derive_compiled.py, docs/compiled.md).
add_test(NAME compiled_generated_code_is_up_to_date
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/derive_compiled.py --check
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# The plotting tool (tools/plot.py, docs/plots.md) with Debian's python3-matplotlib: its error
# paths and sweep/spectrum/compare figures on synthetic data, then a 0.5 s bounce run plotted by
# plot.py and by `railcar run --plot` (every PNG checked).
add_test(NAME plot_tool
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/test_plot.py ErrorPaths SyntheticFigures)
add_test(NAME plot_run_bounce
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/test_plot.py --railcar $<TARGET_FILE:railcar> RunEndToEnd)
set_tests_properties(plot_tool plot_run_bounce PROPERTIES TIMEOUT 300)

# libFuzzer targets of the file parsers (tests/fuzz/run.sh, docs/reliability.md "Fuzzing"): built
# with clang-14 under ASan + UBSan in their own directory, then 3000 inputs each from a fixed seed (repeatable) on tests/corpus/.
find_program(RAILCAR_CLANG14 clang++-14)
if(RAILCAR_CLANG14)
  add_test(NAME fuzz_parsers COMMAND ${PROJECT_SOURCE_DIR}/tests/fuzz/run.sh ${CMAKE_BINARY_DIR}/fuzz 3000)
  set_tests_properties(fuzz_parsers PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77)
endif()

# Benchmarks: built, not run by ctest (speed is measured, never asserted).
find_package(benchmark REQUIRED)
file(GLOB RAILCAR_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/*.cpp)
if(RAILCAR_BENCH_SOURCES)
  add_executable(railcar_benchmarks ${RAILCAR_BENCH_SOURCES})
  target_link_libraries(railcar_benchmarks PRIVATE railcar_core benchmark::benchmark benchmark::benchmark_main)
endif()

# The installed library (docs/library.md): `cmake --install` into a temporary prefix, then the
# tiny project tests/consumer built with find_package(railcar) and run (tests/consumer/run.cmake).
add_test(NAME library_install_consumer
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-test -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
set_tests_properties(library_install_consumer PROPERTIES TIMEOUT 600)
