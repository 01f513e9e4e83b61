roadfuse_add_module(calibration
  SOURCES feed.cpp calibration.cpp
  PUBLIC_DEPS roadfuse::core
  PRIVATE_DEPS tomlplusplus::tomlplusplus)
