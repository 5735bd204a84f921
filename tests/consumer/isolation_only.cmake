# ctest driver (cmake -P): builds the repository with FAULTLINE_BUILD_SIM=OFF (the
# simulator's dependencies are then never searched: cmake/FaultlineDependencies.cmake),
# without its tests (the `asan` preset builds and runs those, with no simulator either:
# tools/asan.sh, in CI), installs it, checks the installed `faultline` finds its bundled
# data under the prefix, then builds and runs tests/consumer against the prefix.
# Inputs: SOURCE_DIR, WORK_DIR.
foreach(var SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "isolation_only.cmake needs -D${var}=...")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK_DIR})
set(build ${WORK_DIR}/build)
set(prefix ${WORK_DIR}/prefix)

function(run step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "isolation-only: step '${step}' failed (${rc}): ${ARGN}")
  endif()
endfunction()

run(configure ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${build} -G Ninja
    -DCMAKE_BUILD_TYPE=Release -DFAULTLINE_BUILD_SIM=OFF
    -DFAULTLINE_BUILD_BENCHMARKS=OFF -DFAULTLINE_BUILD_TESTS=OFF -DFAULTLINE_WERROR=ON
    -DCMAKE_INSTALL_PREFIX=${prefix})
run(build ${CMAKE_COMMAND} --build ${build} -j 2)
run(install ${CMAKE_COMMAND} --install ${build})
# The installed program replays a bundled trace, and calibrates from its bundled default
# parameters found under the prefix, not in the source tree.
run(installed-isolate ${prefix}/bin/faultline isolate --params ${prefix}/share/faultline/scenarios/params/handset.yaml
    ${prefix}/share/faultline/scenarios/traces/transport_vision.jsonl)
file(WRITE ${WORK_DIR}/records.jsonl [=[{"schema":9,"version":"0.1.0","scenario":"s","source":"s.yaml","control":"perceived","episode":0,"seed":1,"status":"succeeded","invalid_reason":"","faults":[],"actions":[],"detection":null,"isolation":null,"latency":{"onset_to_detection_s":null},"objects":[],"features":[{"action_index":0,"times":[0.1,0.2],"models":{"ExternalEvent":"00"}}],"sim_time_s":1.0,"wall_time_s":1.0,"ticks":2}
]=])
execute_process(COMMAND ${prefix}/bin/faultline calibrate ${WORK_DIR}/records.jsonl --out ${WORK_DIR}/p.yaml
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
string(FIND "${err}" "base ${prefix}/share/faultline/scenarios/params/default.yaml" at)
if(NOT rc EQUAL 0 OR at EQUAL -1)
  message(FATAL_ERROR "isolation-only: the installed faultline did not calibrate from its bundled default (${rc}): ${err}")
endif()
run(consumer-configure ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer -B ${WORK_DIR}/consumer
    -G Ninja -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(consumer-build ${CMAKE_COMMAND} --build ${WORK_DIR}/consumer)
run(consumer-run ${WORK_DIR}/consumer/consumer ${SOURCE_DIR}/scenarios/params/default.yaml)
file(REMOVE_RECURSE ${WORK_DIR})
