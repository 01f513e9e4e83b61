roadfuse_add_test(gcode_tests
  SOURCES test_reader.cpp test_roads.cpp test_pairs.cpp test_bad_input.cpp test_corpus.cpp
  LIBS roadfuse_gcode)
target_compile_definitions(gcode_tests PRIVATE
  ROADFUSE_FUZZ_REGRESSION_DIR="${PROJECT_SOURCE_DIR}/tests/fuzz/regression")
