find_package(nlohmann_json 3.10 REQUIRED)
# Tests of pkm::sensitivity: the exact derivatives of the analytic models against central
# finite differences (fast); the FE beam adjoint against central differences of the FE leg
# and against direct differentiation (slow: Gmsh meshes every pose).
pkm_add_test(NAME sensitivity_analytic_tests SOURCES analytic_sensitivity_test.cpp
             LIBS pkm::sensitivity pkm::casefile fmt::fmt LABELS fast)
pkm_add_test(NAME sensitivity_fe_tests SOURCES fe_beam_sensitivity_test.cpp
             LIBS pkm::pipeline pkm::sensitivity pkm::casefile fmt::fmt LABELS slow)
pkm_add_test(NAME sensitivity_fe_solid_tests SOURCES fe_solid_sensitivity_test.cpp
             LIBS pkm::pipeline pkm::sensitivity pkm::casefile fmt::fmt LABELS slow)
pkm_add_test(NAME sensitivity_uncertainty_tests SOURCES uncertainty_test.cpp
             LIBS pkm::pipeline pkm::sensitivity pkm::casefile fmt::fmt LABELS fast)
pkm_add_test(NAME sensitivity_batch_tests SOURCES batch_sensitivity_test.cpp
             LIBS pkm::batch pkm::pipeline pkm::sensitivity pkm::casefile fmt::fmt LABELS slow)
pkm_add_test(NAME sensitivity_joint_solid_tests SOURCES joint_solid_sensitivity_test.cpp
             LIBS pkm::pipeline pkm::sensitivity pkm::casefile pkm::mesh fmt::fmt LABELS slow)
