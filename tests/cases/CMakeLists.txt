pkm_add_test(NAME cases_tests SOURCES case_file_test.cpp LIBS pkm::cases pkm::geometry)
