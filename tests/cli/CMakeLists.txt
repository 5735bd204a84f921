# The faultline program's commands in-process: argument errors, exit codes, golden
# isolation results of the bundled example traces.
faultline_test(cli_test SOURCES cli_test.cc LIBS faultline_cli faultline::common)

# The corpus of malformed inputs (tests/data/malformed) through the real program: exit 1 or
# 2 with the place named, nothing written.
faultline_test(cli_malformed_input_test SOURCES malformed_input_test.cc)
add_dependencies(cli_malformed_input_test faultline)
if(FAULTLINE_BUILD_SIM)
  target_compile_definitions(cli_malformed_input_test PRIVATE FAULTLINE_WITH_SIM)
endif()

# Whole episodes and a small campaign through the real program (its sanitized run in the
# `asan` build).
if(FAULTLINE_BUILD_SIM)
  faultline_test(cli_program_episodes_test SOURCES program_episodes_test.cc LIBS nlohmann_json::nlohmann_json)
  add_dependencies(cli_program_episodes_test faultline)
endif()
