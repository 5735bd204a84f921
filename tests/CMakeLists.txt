find_package(GTest REQUIRED)
include(GoogleTest)

# faultline_test(<name> SOURCES ... LIBS ...): one GoogleTest executable, tests
# discovered by ctest, run from the source tree so data paths are stable.
function(faultline_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} faultline_test_support GTest::gtest GTest::gmock)
  faultline_warnings(${name})
  gtest_discover_tests(${name} WORKING_DIRECTORY ${FAULTLINE_SOURCE_DIR}
    DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

# Shared test support: data path helper and a main that fails on warnings.
add_library(faultline_test_support STATIC support/test_main.cc support/test_paths.cc)
target_include_directories(faultline_test_support PUBLIC support)
target_compile_definitions(faultline_test_support PUBLIC
  FAULTLINE_SOURCE_DIR="${FAULTLINE_SOURCE_DIR}"
  FAULTLINE_BINARY_DIR="${CMAKE_BINARY_DIR}")
target_link_libraries(faultline_test_support PUBLIC GTest::gtest)
faultline_warnings(faultline_test_support)

add_subdirectory(isolation)
add_subdirectory(isolation_yaml)
if(FAULTLINE_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(FAULTLINE_BUILD_SIM)
  add_subdirectory(slurm)
  add_subdirectory(campaign)
  add_subdirectory(report)
  foreach(dir robots sim render perception episode)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
endif()

# The isolation-only configuration and an installed-package consumer, built in a
# scratch tree. Skipped inside that very configuration (no recursion).
if(FAULTLINE_BUILD_SIM)
  add_test(NAME IsolationOnly.BuildsTestsInstallsAndLinksFromConsumer
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${FAULTLINE_SOURCE_DIR}
      -DWORK_DIR=${CMAKE_BINARY_DIR}/isolation-only-check
      -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/isolation_only.cmake)
  set_tests_properties(IsolationOnly.BuildsTestsInstallsAndLinksFromConsumer PROPERTIES TIMEOUT 900)
endif()
