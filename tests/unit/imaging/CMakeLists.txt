roadfuse_add_test(imaging_tests
  SOURCES test_canvas.cpp
  LIBS roadfuse_imaging)
