configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/version.hpp @ONLY)
roadfuse_add_module(core
  SOURCES error.cpp atomic_file.cpp json_output.cpp parse.cpp
  PUBLIC_DEPS nlohmann_json::nlohmann_json)
target_include_directories(roadfuse_core PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
