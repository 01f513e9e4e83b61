find_package(ZLIB REQUIRED)
roadfuse_add_module(gcode
  SOURCES reader.cpp slicer.cpp features.cpp roads.cpp pairs.cpp summary.cpp
  PUBLIC_DEPS roadfuse::core
  PRIVATE_DEPS ZLIB::ZLIB)
