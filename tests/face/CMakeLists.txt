animconv_test(face
  SOURCES timeline_builder.cpp lips_test.cpp face_signals_test.cpp dyad_test.cpp gaze_net_test.cpp
          bank_fragment.cpp bank_section21_test.cpp group_gaze_test.cpp
  DEPS animconv::behavior animconv::patnet animconv::scene animconv::speech)

# Not a test: finds the seeds that show the whole §2.1 fragment (docs/face-gaze.md).
add_executable(bank-seed-search bank_seed_search.cpp bank_fragment.cpp)
target_include_directories(bank-seed-search PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bank-seed-search PRIVATE animconv::behavior animconv::scene animconv::speech fmt::fmt)
animconv_warnings(bank-seed-search)
