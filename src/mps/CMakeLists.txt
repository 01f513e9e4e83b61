roadfuse_add_module(mps
  SOURCES kernel.cpp particles.cpp neighbours.cpp pairs.cpp operators.cpp fluid_material.cpp
          linear_solver.cpp ic0.cpp deflation.cpp surface_tension.cpp kinematics.cpp viscosity.cpp pressure.cpp
          heat.cpp shifting.cpp step.cpp coupled.cpp lattice.cpp validation.cpp validation_flow.cpp
          validation_free_surface.cpp validation_heat.cpp
  PUBLIC_DEPS roadfuse::core roadfuse::materials
  PRIVATE_DEPS Eigen3::Eigen)
# The pair geometry's square roots vectorise only when they need not set errno.
set_source_files_properties(pairs.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
