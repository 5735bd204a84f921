faultline_test(tools_cli_test SOURCES cli_test.cc LIBS faultline_tools)
