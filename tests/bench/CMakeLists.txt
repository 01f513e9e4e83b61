# Benchmarks: every tests/bench/bench_NAME.cpp becomes the program bench_NAME, linked against
# every module library. Run them through tests/bench/run.sh NAME [--json].
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src IN LISTS bench_sources)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    ROADFUSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ROADFUSE_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    ROADFUSE_BINARY="$<TARGET_FILE:roadfuse>")
  target_link_libraries(${name} PRIVATE roadfuse_warnings)
  foreach(module IN LISTS ROADFUSE_MODULES)
    if(TARGET roadfuse_${module})
      target_link_libraries(${name} PRIVATE roadfuse_${module})
    endif()
  endforeach()
endforeach()
