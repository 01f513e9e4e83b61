# CGAL is used only here, in polygon_ops.cpp and boundary.cpp, and linked PRIVATE so that its
# compile flags (-frounding-math) and headers do not spread to other modules.
find_package(CGAL REQUIRED)
roadfuse_add_module(geometry
  SOURCES types.cpp polygon_ops.cpp boundary.cpp gap.cpp road_model.cpp gap_figure.cpp
  PUBLIC_DEPS roadfuse::core
  PRIVATE_DEPS CGAL::CGAL)
# GCC 12 reports a false -Wmaybe-uninitialized inside CGAL's Epic_converter (std::pair of a
# Direction_2) when optimising with the sanitizers; only the two CGAL files are exempted.
set_source_files_properties(polygon_ops.cpp boundary.cpp PROPERTIES
  COMPILE_OPTIONS -Wno-maybe-uninitialized)
