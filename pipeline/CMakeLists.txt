# pkm::pipeline: one pose through every model: the FE leg of a case at a pose in the
# analytic model's convention, the assumption chain between the two, and the process's
# superelement cache of the reduced solid leg and of the joint solids.
pkm_add_library(pipeline SOURCES leg_evaluation.cpp superelement_store.cpp assumption_chain.cpp case_sensitivity.cpp
  fe_architecture_derivatives.cpp fe_beam_sensitivity.cpp fe_solid_sensitivity.cpp fe_joint_sensitivity.cpp joint_solids.cpp joint_matrix_cache.cpp sampled_link_bodies.cpp extrapolated_solid.cpp pose_evaluation.cpp)
target_link_libraries(pkm_pipeline PUBLIC pkm::casefile pkm::analytic pkm::mesh pkm::fem pkm::sensitivity pkm::joints PRIVATE fmt::fmt)
