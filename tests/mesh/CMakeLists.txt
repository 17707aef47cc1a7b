# Tests of pkm::mesh: the joints' name tables, the beam leg's model builder, the Gmsh tube mesher
# (and pkm::fem on the meshed tube), the Gmsh session state and the superelement cache.
pkm_add_test(NAME mesh_joint_names_test SOURCES joint_names_test.cpp LIBS pkm::mesh)
pkm_add_test(NAME mesh_tube_mesher_test SOURCES tube_mesher_test.cpp LIBS pkm::mesh Gmsh::Gmsh)
pkm_add_test(NAME mesh_tube_cantilever_test SOURCES tube_cantilever_test.cpp LIBS pkm::mesh LABELS slow)
pkm_add_test(NAME mesh_gmsh_session_state_test SOURCES gmsh_session_state_test.cpp LIBS pkm::mesh Gmsh::Gmsh LABELS slow)
pkm_add_test(NAME mesh_ccx_crosscheck_test SOURCES ccx_crosscheck_test.cpp LIBS pkm::test_support pkm::mesh LABELS slow)
# Slow: libgmsh leaks inside its surface mesher, which LeakSanitizer reports (the sanitizer
# build runs the fast tests only).
pkm_add_test(NAME mesh_superelement_cache_test SOURCES superelement_cache_test.cpp LIBS pkm::mesh LABELS slow)
pkm_add_test(NAME mesh_leg_beam_model_test SOURCES leg_beam_model_test.cpp LIBS pkm::mesh pkm::fem pkm::geometry)
