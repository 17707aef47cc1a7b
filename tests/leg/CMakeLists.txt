pkm_add_test(NAME leg_tests SOURCES leg_beam_model_test.cpp LIBS pkm::mesh pkm::fem pkm::geometry)
