include(GoogleTest)

# faultline_test(<name> SOURCES ... LIBS ...): one GoogleTest executable, tests
# discovered by ctest, run from the source tree so data paths are stable. A test links
# the library it tests, never the CLI (the CLI's own tests excepted) or another test.
function(faultline_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} faultline_test_support GTest::gtest GTest::gmock)
  faultline_warnings(${name})
  gtest_discover_tests(${name} WORKING_DIRECTORY ${FAULTLINE_SOURCE_DIR}
    DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

# Shared test support: data paths, golden files, running the built programs, and a main
# that fails on warnings.
add_library(faultline_test_support STATIC support/test_main.cc support/test_paths.cc support/golden.cc
  support/program.cc)
target_include_directories(faultline_test_support PUBLIC support)
target_compile_definitions(faultline_test_support PRIVATE
  FAULTLINE_SOURCE_DIR="${FAULTLINE_SOURCE_DIR}"
  FAULTLINE_BINARY_DIR="${CMAKE_BINARY_DIR}")
target_link_libraries(faultline_test_support PUBLIC GTest::gtest nlohmann_json::nlohmann_json)
faultline_warnings(faultline_test_support)

# Bottom to top, as the libraries.
add_subdirectory(isolation)
add_subdirectory(isolation_yaml)
if(FAULTLINE_BUILD_TOOLS)
  add_subdirectory(common)
  add_subdirectory(record)
  add_subdirectory(learned)
  add_subdirectory(scoring)
  add_subdirectory(cli)
  add_subdirectory(fuzz)
endif()
if(FAULTLINE_BUILD_SIM AND FAULTLINE_SIM_SUITES)
  add_subdirectory(robots)
  add_subdirectory(sim)
  add_subdirectory(render)
  add_subdirectory(perception)
  if(FAULTLINE_BUILD_TOOLS)
    add_subdirectory(testbed)
    add_subdirectory(campaign)
    add_subdirectory(slurm)
  endif()
  # The isolation-only configuration and an installed-package consumer, built in a
  # scratch tree (not inside that very configuration: no recursion).
  add_test(NAME IsolationOnly.BuildsInstallsAndLinksFromConsumer
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${FAULTLINE_SOURCE_DIR}
      -DWORK_DIR=${CMAKE_BINARY_DIR}/isolation-only-check
      -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/isolation_only.cmake)
  set_tests_properties(IsolationOnly.BuildsInstallsAndLinksFromConsumer PROPERTIES TIMEOUT 900)
endif()
