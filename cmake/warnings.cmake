# One interface target carries the project's warnings and, when asked, the sanitizers.
add_library(roadfuse_warnings INTERFACE)
target_compile_options(roadfuse_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(ROADFUSE_SANITIZE)
  target_compile_options(roadfuse_warnings INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(roadfuse_warnings INTERFACE -fsanitize=address,undefined)
endif()

# roadfuse_add_module(NAME SOURCES... [DEPS ...]) builds src/NAME as roadfuse_NAME.
function(roadfuse_add_module name)
  cmake_parse_arguments(M "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(roadfuse_${name} STATIC ${M_SOURCES})
  add_library(roadfuse::${name} ALIAS roadfuse_${name})
  target_include_directories(roadfuse_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(roadfuse_${name} PUBLIC roadfuse_warnings ${M_PUBLIC_DEPS}
                                         PRIVATE ${M_PRIVATE_DEPS})
endfunction()
