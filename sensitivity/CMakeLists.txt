# pkm::sensitivity — derivatives and elasticities of the stiffness with respect to the
# physical inputs of a case: the analytic models in closed form, the FE beam leg by the
# adjoint of its condensation (docs/sensitivity.md).
pkm_add_library(sensitivity SOURCES inputs.cpp analytic_derivatives.cpp analytic_geometric_derivative.cpp fe_beam_derivatives.cpp
  fe_solid_derivatives.cpp condensed_body.cpp joint_solid_input.cpp joint_solid_derivatives.cpp spring_terms.cpp fe_leg_geometric_derivative.cpp responses.cpp
  uncertainty.cpp)
target_link_libraries(pkm_sensitivity PUBLIC pkm::analytic pkm::geometry pkm::mesh pkm::fem pkm::core Eigen3::Eigen
                      PRIVATE fmt::fmt)
# What `pkmfem` (the analytic commands) links of this room.
pkm_light_sources(inputs.cpp uncertainty.cpp joint_solid_input.cpp)
