animconv_test(cli SOURCES cli_test.cpp DEPS animconv::core)
