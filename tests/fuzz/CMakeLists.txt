# Fuzz targets for the strict readers (README "Fuzzing").
# Each <name>_fuzz.cc holds an entry function (fuzz_targets.h) and LLVMFuzzerTestOneInput.
#   normal build:    fuzz_regression_test replays corpus/<name>/ and regressions/<name>/
#                    through the entry functions, without libFuzzer;
#   FAULTLINE_FUZZ:  one libFuzzer program <name>_fuzz per target (the `fuzz` preset,
#                    tools/fuzz.sh).
# The first three need only the isolation-only build. The scenario, campaign and URDF
# readers need robots/ (urdfdom, KDL, assimp) and the simulator's specifications but not
# Bullet, OSMesa or PCL: FAULTLINE_BUILD_READERS builds just those libraries (sim_base,
# perception_params, scenario, campaign_spec) in the fuzz preset; the isolation-only build
# has no such targets. Each reader target's file says where its boundary is.
set(FUZZ_TARGETS params_yaml trace_file episode_record)
set(FUZZ_LIBS faultline::isolation_yaml faultline::isolation faultline::record faultline::common)
if(FAULTLINE_BUILD_READERS)
  list(APPEND FUZZ_TARGETS scenario_yaml campaign_yaml urdf_model)
  list(APPEND FUZZ_LIBS faultline::campaign_spec faultline::scenario faultline::sim_base faultline::robots)
endif()

set(fuzz_sources)
foreach(t IN LISTS FUZZ_TARGETS)
  list(APPEND fuzz_sources ${t}_fuzz.cc)
endforeach()
faultline_test(fuzz_regression_test SOURCES fuzz_regression_test.cc ${fuzz_sources} LIBS ${FUZZ_LIBS})
target_compile_definitions(fuzz_regression_test PRIVATE FAULTLINE_FUZZ_NO_MAIN
  FAULTLINE_SOURCE_DIR="${FAULTLINE_SOURCE_DIR}" $<$<BOOL:${FAULTLINE_BUILD_READERS}>:FAULTLINE_FUZZ_READERS>)

if(FAULTLINE_FUZZ)
  foreach(t IN LISTS FUZZ_TARGETS)
    add_executable(${t}_fuzz ${t}_fuzz.cc)
    target_link_libraries(${t}_fuzz PRIVATE ${FUZZ_LIBS})
    target_compile_definitions(${t}_fuzz PRIVATE FAULTLINE_SOURCE_DIR="${FAULTLINE_SOURCE_DIR}")
    target_link_options(${t}_fuzz PRIVATE -fsanitize=fuzzer)
    faultline_warnings(${t}_fuzz)
  endforeach()
endif()
