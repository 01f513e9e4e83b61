if(NOT TARGET roadfuse_check)
  return()
endif()
roadfuse_add_test(check_tests SOURCES test_classes.cpp test_cache.cpp test_check.cpp
  LIBS roadfuse_check roadfuse_gcode roadfuse_geometry)
