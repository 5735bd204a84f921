# Fuzz targets for the strict readers that build without the simulator (README "Fuzzing").
# Each <name>_fuzz.cc holds an entry function (fuzz_targets.h) and LLVMFuzzerTestOneInput.
#   normal build:    fuzz_regression_test replays corpus/<name>/ and regressions/<name>/
#                    through the entry functions, without libFuzzer;
#   FAULTLINE_FUZZ:  one libFuzzer program <name>_fuzz per target (the `fuzz` preset,
#                    tools/fuzz.sh).
# The scenario, URDF and campaign readers need the simulator build and have no target yet.
set(FUZZ_TARGETS params_yaml trace_file episode_record)
set(FUZZ_LIBS faultline::isolation_yaml faultline::isolation faultline::record faultline::common)

set(fuzz_sources)
foreach(t IN LISTS FUZZ_TARGETS)
  list(APPEND fuzz_sources ${t}_fuzz.cc)
endforeach()
faultline_test(fuzz_regression_test SOURCES fuzz_regression_test.cc ${fuzz_sources} LIBS ${FUZZ_LIBS})
target_compile_definitions(fuzz_regression_test PRIVATE FAULTLINE_FUZZ_NO_MAIN
  FAULTLINE_SOURCE_DIR="${FAULTLINE_SOURCE_DIR}")

if(FAULTLINE_FUZZ)
  foreach(t IN LISTS FUZZ_TARGETS)
    add_executable(${t}_fuzz ${t}_fuzz.cc)
    target_link_libraries(${t}_fuzz PRIVATE ${FUZZ_LIBS})
    target_compile_definitions(${t}_fuzz PRIVATE FAULTLINE_SOURCE_DIR="${FAULTLINE_SOURCE_DIR}")
    target_link_options(${t}_fuzz PRIVATE -fsanitize=fuzzer)
    faultline_warnings(${t}_fuzz)
  endforeach()
endif()
