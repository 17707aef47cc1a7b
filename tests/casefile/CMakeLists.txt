pkm_add_test(NAME casefile_tests SOURCES case_file_test.cpp LIBS pkm::casefile pkm::geometry)
