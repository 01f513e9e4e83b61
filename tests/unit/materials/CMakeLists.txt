roadfuse_add_test(materials_tests
  SOURCES test_enthalpy.cpp test_carreau.cpp test_material_file.cpp
  LIBS roadfuse_materials)
