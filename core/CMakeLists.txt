# pkm::core: units, the content hash, atomic files, text escaping, the error root, the 6x6
# types. Nothing but Eigen and fmt.
pkm_add_library(core SOURCES error.cpp hash.cpp atomic_file.cpp text_escape.cpp)
target_link_libraries(pkm_core PUBLIC Eigen3::Eigen PRIVATE fmt::fmt)
