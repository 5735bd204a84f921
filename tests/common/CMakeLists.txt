# What every tools library shares: durable output and the kinds of paths it accepts, and
# the strict JSON reader (duplicate keys, numbers beyond double).
faultline_test(common_test SOURCES files_test.cc json_reader_test.cc LIBS faultline::common)
