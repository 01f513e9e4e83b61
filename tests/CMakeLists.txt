find_package(GTest REQUIRED)
include(GoogleTest)

# roadfuse_add_test(NAME SOURCES... LIBS ...): a GoogleTest binary labelled "unit".
function(roadfuse_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE roadfuse_warnings GTest::gtest GTest::gtest_main ${T_LIBS})
  target_compile_definitions(${name} PRIVATE
    ROADFUSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ROADFUSE_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  set(labels unit ${T_LABELS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${labels}")
endfunction()

foreach(module IN LISTS ROADFUSE_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/unit/${module}/CMakeLists.txt)
    add_subdirectory(unit/${module})
  endif()
endforeach()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()
