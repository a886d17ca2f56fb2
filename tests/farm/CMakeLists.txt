# The render farm. test_farm needs no cluster (chunking, the mux's frame check); the cases of
# test_farm_slurm submit to a real one-node Slurm cluster, which the fixture starts once for
# all of them (scripts/slurm-local) and always stops, also when a case fails. Its folder is
# in /tmp, named for this build tree, so that munged (user munge) can reach it and two build
# trees' clusters never meet.
if(NOT TARGET animconv_farm)
  return()
endif()

animconv_test(farm
  SOURCES farm_units_test.cpp frame_check_test.cpp
  DEPS animconv::farm animconv::render OpenImageIO::OpenImageIO)

string(MD5 _build_hash "${PROJECT_BINARY_DIR}")
string(SUBSTRING "${_build_hash}" 0 10 _build_hash)
set(ANIMCONV_TEST_CLUSTER "/tmp/animconv-slurm-test-${_build_hash}")
add_test(NAME farm.cluster-up COMMAND ${PROJECT_SOURCE_DIR}/scripts/slurm-local up --dir ${ANIMCONV_TEST_CLUSTER})
add_test(NAME farm.cluster-down COMMAND ${PROJECT_SOURCE_DIR}/scripts/slurm-local down --dir ${ANIMCONV_TEST_CLUSTER})
set_tests_properties(farm.cluster-up PROPERTIES FIXTURES_SETUP farm_cluster LABELS "farm")
set_tests_properties(farm.cluster-down PROPERTIES FIXTURES_CLEANUP farm_cluster LABELS "farm")

animconv_test(farm_slurm
  SOURCES farm_slurm_test.cpp farm_test_support.cpp
  DEPS animconv::farm animconv::render OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json
  LABEL farm
  PROPERTIES FIXTURES_REQUIRED farm_cluster)
target_compile_definitions(test_farm_slurm PRIVATE ANIMCONV_TEST_SLURM_CONF="${ANIMCONV_TEST_CLUSTER}/slurm.conf")
