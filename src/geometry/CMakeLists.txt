# CGAL is used only here, in polygon_ops.cpp and boundary.cpp, and linked PRIVATE so that its
# compile flags (-frounding-math) and headers do not spread to other modules.
find_package(CGAL REQUIRED)
roadfuse_add_module(geometry
  SOURCES types.cpp polygon_ops.cpp boundary.cpp gap.cpp road_model.cpp gap_figure.cpp
  PUBLIC_DEPS roadfuse::core
  PRIVATE_DEPS CGAL::CGAL)
# GCC 12 reports a false -Wmaybe-uninitialized inside CGAL's Epic_converter (std::pair of a
# Direction_2) when optimising with the sanitizers; only the two CGAL files are exempted.
# UBSan's vptr check also fires inside CGAL's arrangement iterators (Arrangement_2_iterators.h
# downcasts its face base to the derived face), which is CGAL's own code: the two files that
# include CGAL are built without that one check; the rest of UBSan stays on.
set(cgal_file_options -Wno-maybe-uninitialized)
if(ROADFUSE_SANITIZE)
  list(APPEND cgal_file_options -fno-sanitize=vptr)
endif()
set_source_files_properties(polygon_ops.cpp boundary.cpp PROPERTIES
  COMPILE_OPTIONS "${cgal_file_options}")
