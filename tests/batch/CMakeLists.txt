# Batch runs: resume, store refusal, failing poses, records vs direct evaluation, the full
# record check, report vs store (fast, in-process); two-rank MPI vs serial, a dying rank,
# report figures, interruption by signals, full and read-only file systems (slow, through
# the pkmfem binary and mpirun).
find_package(nlohmann_json 3.10 REQUIRED)
add_library(pkm_batch_test_support STATIC batch_test_support.cpp)
target_link_libraries(pkm_batch_test_support PUBLIC pkm::batch pkm::postproc nlohmann_json::nlohmann_json
                      GTest::gtest PRIVATE pkm::compile_options)
target_compile_definitions(pkm_batch_test_support PRIVATE PKM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
pkm_add_test(NAME batch_tests SOURCES batch_store_test.cpp batch_report_test.cpp study_test.cpp record_check_test.cpp
             record_blocks_test.cpp
             LIBS pkm_batch_test_support LABELS fast)
# Slow: meshes link bodies with Gmsh (libgmsh's leaks trip LeakSanitizer in the fast set).
pkm_add_test(NAME batch_reduced_tests SOURCES batch_reduced_test.cpp LIBS pkm_batch_test_support LABELS slow)
pkm_add_test(NAME batch_joint_solids_tests SOURCES batch_joint_solids_test.cpp LIBS pkm_batch_test_support LABELS slow)
pkm_add_test(NAME batch_extrapolated_tests SOURCES batch_extrapolated_test.cpp LIBS pkm_batch_test_support LABELS slow)
