# FindOpenBLAS: the threaded OpenBLAS (Debian's libopenblas-dev). CHOLMOD's supernodal
# factorization calls BLAS/LAPACK; Debian's default reference BLAS is 2-3x slower.
# Defines OpenBLAS::OpenBLAS.
find_library(OpenBLAS_LIBRARY NAMES openblas
  PATHS /usr/lib/x86_64-linux-gnu/openblas-pthread /usr/lib/x86_64-linux-gnu)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(OpenBLAS REQUIRED_VARS OpenBLAS_LIBRARY)
if(OpenBLAS_FOUND AND NOT TARGET OpenBLAS::OpenBLAS)
  add_library(OpenBLAS::OpenBLAS UNKNOWN IMPORTED)
  set_target_properties(OpenBLAS::OpenBLAS PROPERTIES IMPORTED_LOCATION "${OpenBLAS_LIBRARY}")
endif()
mark_as_advanced(OpenBLAS_LIBRARY)
