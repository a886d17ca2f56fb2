animconv_test(patnet
  SOURCES test_patnet.cpp test_patnet_sync.cpp
  DEPS animconv::patnet)
