# pkm::analytic — the virtual-work stiffness model of the paper (Eqs. 27-43) and the
# self-consistent variant, the change of reference point, indices, fits and sweeps.
# Depends on pkm::geometry only.
pkm_add_library(analytic SOURCES
  physical_parameters.cpp
  model_options.cpp
  stiffness_matrix.cpp
  component_stiffness.cpp
  jacobians.cpp
  stiffness_model.cpp
  indices.cpp
  printed_matrix.cpp
  fit.cpp
  sign_slip.cpp
  subworkspace.cpp)
target_link_libraries(pkm_analytic PUBLIC pkm::geometry Eigen3::Eigen PRIVATE fmt::fmt)
