# pkm::core: units, the content hash, atomic files, file locks, text escaping, the error root, the 6x6
# types. Nothing but Eigen and fmt.
pkm_add_library(core SOURCES error.cpp hash.cpp atomic_file.cpp file_lock.cpp text_escape.cpp)
target_link_libraries(pkm_core PUBLIC Eigen3::Eigen PRIVATE fmt::fmt)
