# Tests of pkm::fem: one file per element family / component, closed forms and hand
# solutions only.
pkm_add_test(NAME fem_section_test SOURCES section_test.cpp LIBS pkm::fem)
pkm_add_test(NAME fem_beam3d_test SOURCES beam3d_test.cpp LIBS pkm::fem)
pkm_add_test(NAME fem_spring6_test SOURCES spring6_test.cpp LIBS pkm::fem)
pkm_add_test(NAME fem_constraints_test SOURCES constraints_test.cpp LIBS pkm::fem)
pkm_add_test(NAME fem_linear_solver_test SOURCES linear_solver_test.cpp LIBS pkm::fem)
pkm_add_test(NAME fem_static_analysis_test SOURCES static_analysis_test.cpp LIBS pkm::fem)
pkm_add_test(NAME fem_tet4_test SOURCES tet4_test.cpp LIBS pkm::fem)
pkm_add_test(NAME fem_tet10_test SOURCES tet10_test.cpp LIBS pkm::fem)
pkm_add_test(NAME fem_hex8_test SOURCES hex8_test.cpp LIBS pkm::fem)
pkm_add_test(NAME fem_hex20_test SOURCES hex20_test.cpp LIBS pkm::fem)
pkm_add_test(NAME fem_convergence_table_test SOURCES convergence_table_test.cpp LIBS pkm::fem)
pkm_add_test(NAME fem_contact_test SOURCES contact_test.cpp LIBS pkm::fem)
