cmake_minimum_required(VERSION 3.25)
project(roadfuse VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ROADFUSE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ROADFUSE_TESTS "Build the test suite" ON)
option(ROADFUSE_BENCH "Build the benchmarks" ON)
option(ROADFUSE_FUZZ "Build libFuzzer targets (needs clang)" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Rebuilds of unchanged sources come from ccache when it is installed; paths are hashed
# relative to the checkout, so another clone of the same sources hits the same entries.
find_program(ROADFUSE_CCACHE ccache)
if(ROADFUSE_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}
      CCACHE_NOHASHDIR=1 ${ROADFUSE_CCACHE})
endif()

include(cmake/warnings.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(tomlplusplus 3 REQUIRED)

# Every module under src/ builds one library; the CLI links them.
set(ROADFUSE_MODULES core materials calibration gcode mps scenes geometry imaging planning clog check)
foreach(module IN LISTS ROADFUSE_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/${module}/CMakeLists.txt)
    add_subdirectory(src/${module})
  endif()
endforeach()
add_subdirectory(src/cli)

if(ROADFUSE_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ROADFUSE_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/bench/CMakeLists.txt)
  add_subdirectory(tests/bench)
endif()
if(ROADFUSE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
