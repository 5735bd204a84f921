# The faultline program's commands in-process: argument errors, exit codes, golden
# isolation results of the bundled example traces.
faultline_test(cli_test SOURCES cli_test.cc LIBS faultline_cli faultline::common)
