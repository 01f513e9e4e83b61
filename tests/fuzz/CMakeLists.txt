# libFuzzer target for the G-code reader and the whole analysis (clang only):
#   CXX=clang++ cmake -S . -B build-fuzz -DROADFUSE_FUZZ=ON -DROADFUSE_TESTS=OFF -DROADFUSE_BENCH=OFF
#   cmake --build build-fuzz --target fuzz_gcode
#   build-fuzz/bin/fuzz_gcode -max_total_time=300 -max_len=4096 tests/fuzz/corpus
# Crashing inputs are kept in tests/fuzz/regression and replayed by the unit tests.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "ROADFUSE_FUZZ needs clang (libFuzzer); fuzz targets skipped")
  return()
endif()
find_package(ZLIB REQUIRED)
file(GLOB gcode_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/gcode/*.cpp)
add_executable(fuzz_gcode fuzz_gcode.cpp ${gcode_sources})
target_include_directories(fuzz_gcode PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(fuzz_gcode PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined
                                          -fno-sanitize-recover=undefined)
target_link_options(fuzz_gcode PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(fuzz_gcode PRIVATE roadfuse_core ZLIB::ZLIB)
