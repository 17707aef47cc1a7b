# Tests of the joint-stiffness extraction (issue 6): joint solids, bonded interface.
pkm_add_test(NAME joints_options_test SOURCES joint_options_test.cpp LIBS pkm::mesh)
pkm_add_test(NAME joints_models_test SOURCES joint_models_test.cpp LIBS pkm::mesh LABELS slow)
pkm_add_test(NAME joints_hertz_contact_test SOURCES hertz_contact_test.cpp LIBS pkm::mesh LABELS slow)
pkm_add_test(NAME joints_hertz_cylinder_test SOURCES hertz_cylinder_test.cpp LIBS pkm::mesh LABELS slow)
