# pkm::fem: a small, generic linear-static FE library (no mechanism, Gmsh or VTK here).
# SuiteSparse is linked PRIVATE: it lives only behind linear_solver.hpp.
pkm_add_library(fem SOURCES
  material.cpp
  section.cpp
  beam3d.cpp
  spring6.cpp
  solid_shapes.cpp
  model.cpp
  constraints.cpp
  assembly.cpp
  linear_solver.cpp
  cholmod_solver.cpp
  supernodal_forward.cpp
  umfpack_solver.cpp
  static_analysis.cpp
  element_results.cpp
  convergence_table.cpp)
# OpenMP only to cap CHOLMOD's own OpenMP threads (see SolverOptions::openmp_threads).
find_package(OpenMP REQUIRED COMPONENTS CXX)
target_link_libraries(pkm_fem
  PUBLIC Eigen3::Eigen fmt::fmt
  PRIVATE SuiteSparse::CHOLMOD SuiteSparse::UMFPACK OpenBLAS::OpenBLAS OpenMP::OpenMP_CXX)

# Frictionless node-to-surface penalty contact, active set (issue 6).
target_sources(pkm_fem PRIVATE contact.cpp active_set_matrix.cpp dense_lu.cpp)
