# End-to-end tests of the roadfuse binary: every tests/cli/test_*.cpp, labelled "cli".
file(GLOB cli_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
if(cli_test_sources)
  add_executable(cli_tests ${cli_test_sources})
  target_link_libraries(cli_tests PRIVATE roadfuse_warnings roadfuse_core GTest::gtest GTest::gtest_main)
  target_include_directories(cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(cli_tests PRIVATE
    ROADFUSE_BINARY="$<TARGET_FILE:roadfuse>"
    ROADFUSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ROADFUSE_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  add_dependencies(cli_tests roadfuse)
  gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)
endif()
