# Tests of pkm::analytic: the printed K10/K30, Jacobians against finite differences of the
# kinematics, the adjoint map against direct evaluation, symmetry/PSD at random poses.
pkm_add_test(NAME analytic_printed_test SOURCES printed_matrices_test.cpp
             LIBS pkm::analytic tomlplusplus::tomlplusplus fmt::fmt LABELS fast)
pkm_add_test(NAME analytic_model_test SOURCES jacobian_fd_test.cpp reference_point_test.cpp model_properties_test.cpp
             model_options_test.cpp
             LIBS pkm::analytic fmt::fmt LABELS fast)
pkm_add_test(NAME analytic_cases_test SOURCES analytic_cases_test.cpp
             LIBS pkm::casefile pkm::analytic tomlplusplus::tomlplusplus LABELS fast)
