# pkm::fem: a generic FE library: elements, materials and sections, the model and its
# constraints, assembly, linear-static analysis and condensation, superelements (static
# condensation onto boundary nodes, their file format), convergence tables and
# Richardson extrapolation; solvers/ (LinearSolver over CHOLMOD and UMFPACK, the only place
# SuiteSparse appears, linked PRIVATE) and contact/ (frictionless node-to-surface contact).
# No mechanism, Gmsh or VTK here.
pkm_add_library(fem SOURCES
  material.cpp
  section.cpp
  beam3d.cpp
  spring6.cpp
  solid_shapes.cpp
  model.cpp
  constraints.cpp
  assembly.cpp
  static_analysis.cpp
  superelement.cpp
  superelement_file.cpp
  solid_energy.cpp
  element_results.cpp
  convergence_table.cpp
  richardson.cpp
  richardson_stiffness.cpp
  solvers/linear_solver.cpp
  solvers/cholmod_solver.cpp
  solvers/supernodal_forward.cpp
  solvers/umfpack_solver.cpp
  solvers/dense_lu.cpp
  contact/contact.cpp
  contact/active_set_matrix.cpp
  contact/contact_shape_derivative.cpp)
# OpenMP only to cap CHOLMOD's own OpenMP threads (see SolverOptions::openmp_threads).
find_package(OpenMP REQUIRED COMPONENTS CXX)
target_link_libraries(pkm_fem
  PUBLIC pkm::core Eigen3::Eigen fmt::fmt
  PRIVATE SuiteSparse::CHOLMOD SuiteSparse::UMFPACK OpenBLAS::OpenBLAS OpenMP::OpenMP_CXX)
# What `pkmfem` (the analytic commands) links of this room.
pkm_light_sources(material.cpp)
