animconv_test(patnet
  SOURCES patnet_test.cpp patnet_sync_test.cpp
  DEPS animconv::patnet)
