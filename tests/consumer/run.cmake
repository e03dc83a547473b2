# The ctest test library_install_consumer (docs/library.md): installs the build into a temporary
# prefix, builds tests/consumer against it with find_package(railcar), runs the consumer (with
# RAILCAR_MODELS_DIR) and the installed CLI (without: the models found next to its installation),
# and checks that the installed binaries name no file of the source tree's models/.
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -P run.cmake
foreach(v BUILD_DIR SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "run.cmake: -D${v}= is required")
  endif()
endforeach()
set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

run_step("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(f bin/railcar include/railcar/railcar.h share/railcar/models/boxcar70.yaml share/railcar/tools/plot.py)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
file(GLOB_RECURSE simbody_headers ${prefix}/include/*/simbody/*)
if(simbody_headers)
  message(FATAL_ERROR "Simbody engine headers installed: ${simbody_headers}")
endif()

run_step("configure the consumer" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer -B ${WORK_DIR}/consumer
  -DCMAKE_PREFIX_PATH=${prefix})
run_step("build the consumer" ${CMAKE_COMMAND} --build ${WORK_DIR}/consumer)
run_step("run the consumer" ${CMAKE_COMMAND} -E env RAILCAR_MODELS_DIR=${prefix}/share/railcar/models
  ${WORK_DIR}/consumer/consumer)
message(STATUS "consumer:\n${step_output}")
foreach(expected "engines closedform, simbody, compiled" "samples 41 " "simbody static carbody_vertical_in"
                 "bad key: carbody.weight_lbs" "suite tangent-track regimes 5 ")
  string(FIND "${step_output}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the consumer's output lacks '${expected}'")
  endif()
endforeach()

# the installed program finds its models without help, from any working directory
run_step("installed railcar static" ${CMAKE_COMMAND} -E chdir ${WORK_DIR} ${CMAKE_COMMAND} -E env
  --unset=RAILCAR_MODELS_DIR ${prefix}/bin/railcar static --engine closedform --json)
string(FIND "${step_output}" "${prefix}/share/railcar/models/boxcar70.yaml" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the installed railcar did not use the installed models:\n${step_output}")
endif()

foreach(binary ${prefix}/bin/railcar ${prefix}/lib/librailcar.a)
  file(STRINGS ${binary} hits REGEX "${SOURCE_DIR}/models")
  if(hits)
    message(FATAL_ERROR "${binary} names the source tree's models: ${hits}")
  endif()
endforeach()
message(STATUS "installed railcar, find_package(railcar) and the consumer: OK")
