roadfuse_add_test(planning_tests
  SOURCES test_spacing_search.cpp test_recommend.cpp
  LIBS roadfuse_planning roadfuse_geometry)
