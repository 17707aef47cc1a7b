# Tests of pkm::pipeline: the leg at a pose through the FE pipeline (beam, solid, reduced solid,
# joint solids) against the virtual-work model, closed forms and the assembled alternatives.
pkm_add_test(NAME fe_vs_analytic_tests SOURCES fe_vs_analytic_test.cpp
  LIBS pkm::pipeline pkm::casefile pkm::analytic pkm::postproc pkm::mesh pkm::fem pkm::geometry)
pkm_add_test(NAME solid_leg_tests SOURCES solid_leg_test.cpp
  LIBS pkm::pipeline pkm::casefile pkm::analytic pkm::postproc pkm::mesh pkm::fem pkm::geometry
       VTK::CommonCore VTK::CommonDataModel VTK::IOXML LABELS slow)
pkm_add_test(NAME reduced_leg_tests SOURCES reduced_leg_test.cpp
  LIBS pkm::pipeline pkm::casefile pkm::postproc pkm::mesh pkm::fem pkm::geometry LABELS slow)
pkm_add_test(NAME joint_superelement_tests SOURCES joint_superelement_test.cpp
  LIBS pkm::pipeline pkm::casefile pkm::joints pkm::analytic pkm::mesh pkm::fem pkm::geometry LABELS slow)
pkm_add_test(NAME contact_tangent_leg_tests SOURCES contact_tangent_leg_test.cpp
  LIBS pkm::pipeline pkm::casefile pkm::joints pkm::mesh pkm::fem pkm::geometry LABELS slow)
