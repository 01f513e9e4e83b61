roadfuse_add_module(clog
  SOURCES nozzle.cpp crowding.cpp paper_cells.cpp
  PUBLIC_DEPS roadfuse::core roadfuse::materials)
