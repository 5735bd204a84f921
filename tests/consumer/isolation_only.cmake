# ctest driver (cmake -P): builds the repository with FAULTLINE_BUILD_SIM=OFF and
# every simulator dependency's find_package disabled, runs that build's tests,
# installs it, then builds and runs tests/consumer against the install prefix.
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
    -DCMAKE_BUILD_TYPE=Release -DFAULTLINE_BUILD_SIM=OFF -DFAULTLINE_BUILD_TOOLS=OFF
    -DFAULTLINE_BUILD_BENCHMARKS=OFF -DFAULTLINE_WERROR=ON
    -DCMAKE_DISABLE_FIND_PACKAGE_Bullet=ON -DCMAKE_DISABLE_FIND_PACKAGE_PCL=ON
    -DCMAKE_DISABLE_FIND_PACKAGE_OpenCV=ON -DCMAKE_DISABLE_FIND_PACKAGE_urdfdom=ON
    -DCMAKE_DISABLE_FIND_PACKAGE_orocos_kdl=ON -DCMAKE_DISABLE_FIND_PACKAGE_assimp=ON
    -DCMAKE_INSTALL_PREFIX=${prefix})
run(build ${CMAKE_COMMAND} --build ${build} -j 2)
run(test ${CMAKE_CTEST_COMMAND} --test-dir ${build} --output-on-failure -j 2)
run(install ${CMAKE_COMMAND} --install ${build})
run(consumer-configure ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer -B ${WORK_DIR}/consumer
    -G Ninja -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(consumer-build ${CMAKE_COMMAND} --build ${WORK_DIR}/consumer)
run(consumer-run ${WORK_DIR}/consumer/consumer ${SOURCE_DIR}/scenarios/params/default.yaml)
file(REMOVE_RECURSE ${WORK_DIR})
