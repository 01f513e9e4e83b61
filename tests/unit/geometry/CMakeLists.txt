roadfuse_add_test(geometry_tests
  SOURCES test_polygons.cpp test_boundary.cpp test_gap.cpp test_road_model.cpp
  LIBS roadfuse_geometry)
