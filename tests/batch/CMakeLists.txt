# Batch runs: resume, store refusal, failing poses, records vs direct evaluation, the full
# record check, report vs store (fast, in-process); two-rank MPI vs serial, a dying rank,
# report figures, interruption by signals, full and read-only file systems (slow, through
# the pkmfem binary and mpirun).
find_package(nlohmann_json 3.10 REQUIRED)
pkm_add_test(NAME batch_tests SOURCES batch_test_support.cpp batch_store_test.cpp batch_report_test.cpp study_test.cpp
             record_check_test.cpp
             LIBS pkm::batch pkm::postproc nlohmann_json::nlohmann_json LABELS fast)
# Slow: meshes link bodies with Gmsh (libgmsh's leaks trip LeakSanitizer in the fast set).
pkm_add_test(NAME batch_reduced_tests SOURCES batch_test_support.cpp batch_reduced_test.cpp
             LIBS pkm::batch pkm::postproc nlohmann_json::nlohmann_json LABELS slow)
pkm_add_test(NAME batch_cli_tests SOURCES batch_test_support.cpp batch_cli_test.cpp
             LIBS pkm::batch pkm::postproc nlohmann_json::nlohmann_json LABELS slow)
target_compile_definitions(batch_cli_tests PRIVATE PKMFEM_BINARY="$<TARGET_FILE:pkmfem>"
                           PKM_MPIRUN="${MPIEXEC_EXECUTABLE}")
add_dependencies(batch_cli_tests pkmfem)
pkm_add_test(NAME batch_interrupt_tests SOURCES batch_test_support.cpp batch_interrupt_test.cpp
             LIBS pkm::batch pkm::postproc nlohmann_json::nlohmann_json LABELS slow SERIAL)
target_compile_definitions(batch_interrupt_tests PRIVATE PKMFEM_BINARY="$<TARGET_FILE:pkmfem>"
                           PKM_MPIRUN="${MPIEXEC_EXECUTABLE}")
add_dependencies(batch_interrupt_tests pkmfem)
pkm_add_test(NAME batch_io_tests SOURCES batch_test_support.cpp batch_io_test.cpp
             LIBS pkm::batch pkm::postproc nlohmann_json::nlohmann_json LABELS slow)
target_compile_definitions(batch_io_tests PRIVATE PKMFEM_BINARY="$<TARGET_FILE:pkmfem>")
add_dependencies(batch_io_tests pkmfem)
