file(GLOB material_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/materials/*.toml)
set(embedded_cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_materials.cpp)
add_custom_command(
  OUTPUT ${embedded_cpp}
  COMMAND ${CMAKE_COMMAND} -DMATERIAL_DIR=${PROJECT_SOURCE_DIR}/materials
          -DOUTPUT=${embedded_cpp} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_materials.cmake
  DEPENDS ${material_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_materials.cmake
  COMMENT "Embedding bundled material files")
roadfuse_add_module(materials
  SOURCES material.cpp enthalpy.cpp carreau.cpp material_file.cpp ${embedded_cpp}
  PUBLIC_DEPS roadfuse::core
  PRIVATE_DEPS tomlplusplus::tomlplusplus)
