# Tests of the joint-stiffness extraction: joint solids, bonded and contact interfaces.
pkm_add_test(NAME joints_options_test SOURCES joint_options_test.cpp LIBS pkm::mesh)
pkm_add_test(NAME joints_models_test SOURCES joint_models_test.cpp LIBS pkm::joints LABELS slow)
pkm_add_test(NAME joints_hertz_contact_test SOURCES hertz_contact_test.cpp LIBS pkm::test_support pkm::joints LABELS slow)
pkm_add_test(NAME joints_hertz_cylinder_test SOURCES hertz_cylinder_test.cpp LIBS pkm::test_support pkm::joints LABELS slow)
# [joints], the joint stiffness file, [physical] joint_stiffness_file
pkm_add_test(NAME joints_case_test SOURCES joint_case_test.cpp LIBS pkm::joints)
# fast: a coarse S joint through the bonded pipeline (runs under ASan+UBSan); the joint VTK
# writer on a hand-made tet10 (kept apart: VTK and Gmsh meshing in one test trip ASan in
# libgmsh's Eigen)
pkm_add_test(NAME joints_coarse_test SOURCES joint_coarse_test.cpp LIBS pkm::joints)
pkm_add_test(NAME joints_vtk_test SOURCES joint_vtk_test.cpp
  LIBS pkm::postproc VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
# slow: contact inside the S joint on a coarse mesh (several contact solves)
pkm_add_test(NAME joints_contact_test SOURCES joint_contact_test.cpp LIBS pkm::joints LABELS slow)
# slow: the joints' contact tangent matrices on coarse meshes against the curves and the bonded joint
pkm_add_test(NAME joints_contact_tangent_test SOURCES contact_tangent_test.cpp LIBS pkm::joints LABELS slow)
# slow: the contact tangent's derivatives in the parts' materials against central differences
pkm_add_test(NAME joints_contact_tangent_derivatives_test SOURCES contact_tangent_derivatives_test.cpp LIBS pkm::joints LABELS slow)
# slow: the contact tangent's derivatives in the joints' dimensions against central differences on the morphed meshes
pkm_add_test(NAME joints_contact_tangent_shape_derivatives_test SOURCES contact_tangent_shape_derivatives_test.cpp
  LIBS pkm::joints LABELS slow)
