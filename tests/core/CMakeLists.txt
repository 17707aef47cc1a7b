# Tests of pkm::core: the error kinds and their exit codes, FNV-1a against its published
# test vectors, HTML escaping, atomic writes and their io errors.
pkm_add_test(NAME core_tests SOURCES core_test.cpp LIBS pkm::core)
