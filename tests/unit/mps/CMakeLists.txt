roadfuse_add_test(mps_operator_tests
  SOURCES test_operators.cpp test_matrices.cpp test_predictor.cpp test_capillary_step.cpp
          test_shifting.cpp test_pressure_gradient.cpp test_surface_tension.cpp
          test_dambreak.cpp test_deflation.cpp test_fluid_material.cpp test_failures.cpp
          test_wetting.cpp
  LIBS roadfuse_mps Eigen3::Eigen)
