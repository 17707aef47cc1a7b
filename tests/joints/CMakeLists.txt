# Tests of the joint-stiffness extraction (issue 6): joint solids, bonded interface.
pkm_add_test(NAME joints_options_test SOURCES joint_options_test.cpp LIBS pkm::mesh)
pkm_add_test(NAME joints_models_test SOURCES joint_models_test.cpp LIBS pkm::mesh LABELS slow)
pkm_add_test(NAME joints_hertz_contact_test SOURCES hertz_contact_test.cpp LIBS pkm::mesh LABELS slow)
# issue 6, second milestone: [joints], the joint stiffness file, [physical] joint_stiffness_file
pkm_add_test(NAME joints_case_test SOURCES joint_case_test.cpp LIBS pkm::cases)
# fast: a coarse S joint through the bonded pipeline and its VTK (runs under ASan+UBSan)
pkm_add_test(NAME joints_coarse_test SOURCES joint_coarse_test.cpp
  LIBS pkm::mesh pkm::postproc VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
