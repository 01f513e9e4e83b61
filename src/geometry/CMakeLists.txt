# CGAL is used only here, in polygon_ops.cpp and boundary.cpp, and linked PRIVATE so that its
# compile flags (-frounding-math) and headers do not spread to other modules.
find_package(CGAL REQUIRED)
roadfuse_add_module(geometry
  SOURCES types.cpp polygon_ops.cpp boundary.cpp gap.cpp road_model.cpp gap_figure.cpp
  PUBLIC_DEPS roadfuse::core
  PRIVATE_DEPS CGAL::CGAL)
