roadfuse_add_test(core_tests SOURCES test_parse.cpp test_atomic_file.cpp LIBS roadfuse_core)
