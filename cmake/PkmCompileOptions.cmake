# Warning and sanitizer flags shared by every pkmfem target (not by third-party code).
add_library(pkm_compile_options INTERFACE)
add_library(pkm::compile_options ALIAS pkm_compile_options)
target_compile_options(pkm_compile_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Woverloaded-virtual -Wconversion -Wno-sign-conversion -Wnull-dereference
  -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough)
# Invariants (core/assert.hpp) are checked in Debug and sanitizer builds.
target_compile_definitions(pkm_compile_options INTERFACE $<$<CONFIG:Debug>:PKM_ENABLE_ASSERTIONS>)
if(PKM_SANITIZE)
  target_compile_definitions(pkm_compile_options INTERFACE PKM_ENABLE_ASSERTIONS)
endif()
if(PKM_WERROR)
  target_compile_options(pkm_compile_options INTERFACE -Werror)
endif()
if(PKM_SANITIZE)
  target_compile_options(pkm_compile_options INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
    # -O1 and line tables only: what ASan documents as enough for its reports, and half the
    # compile time of -O2 -g on this tree's Eigen-heavy translation units.
    -O1 -g1)
  target_link_options(pkm_compile_options INTERFACE -fsanitize=address,undefined)
  # The sanitizer build emits out-of-line copies of inline Eigen functions (e.g. the
  # PartialPivLU<MatrixXd> constructor from fem/constraints.cpp); a test executable exports
  # them and they interpose libgmsh's own, differently laid out Eigen copies: ASan reports a
  # bad free inside gmsh::model::mesh::setOrder (polynomialBasis -> compute_inverse) in any
  # test that meshes with Gmsh and links fem's constraints. With hidden visibility the
  # project's copies (template instantiations included) stay private to the executable.
  # (-fvisibility-inlines-hidden is not enough: the constructor is a non-inline template.)
  target_compile_options(pkm_compile_options INTERFACE -fvisibility=hidden)
endif()

# A library of this project: pkm_add_library(geometry SOURCES a.cpp b.cpp) makes
# target pkm_geometry with alias pkm::geometry and the repository root as include root
# (headers are included as "geometry/pose.hpp").
function(pkm_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
  add_library(pkm_${name} STATIC ${ARG_SOURCES})
  add_library(pkm::${name} ALIAS pkm_${name})
  target_include_directories(pkm_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(pkm_${name} PRIVATE pkm::compile_options)
endfunction()

# Sources that `pkmfem` links alone from a library of the finite-element rooms: it loads
# neither Gmsh nor SuiteSparse nor MPI (test pkmfem_loads_no_fe_library), and a unity batch
# would tie such a source to the objects that call them. These build file by file.
function(pkm_light_sources)
  set_source_files_properties(${ARGN} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endfunction()
