roadfuse_add_test(clog_tests
  SOURCES test_crowding.cpp test_nozzle.cpp
  LIBS roadfuse_clog roadfuse_materials)
