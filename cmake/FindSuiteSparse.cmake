# FindSuiteSparse: Debian's SuiteSparse 5.x ships no CMake config, so find it by hand.
# Components: CHOLMOD, UMFPACK (each pulls AMD, CAMD, COLAMD, CCOLAMD, SuiteSparse_config).
# Defines imported targets SuiteSparse::CHOLMOD, SuiteSparse::UMFPACK, SuiteSparse::Config
# and SuiteSparse_VERSION (from SuiteSparse_config.h).
find_path(SuiteSparse_INCLUDE_DIR NAMES SuiteSparse_config.h PATH_SUFFIXES suitesparse)
find_library(SuiteSparse_Config_LIBRARY NAMES suitesparseconfig)

if(SuiteSparse_INCLUDE_DIR AND EXISTS "${SuiteSparse_INCLUDE_DIR}/SuiteSparse_config.h")
  file(STRINGS "${SuiteSparse_INCLUDE_DIR}/SuiteSparse_config.h" _ss_ver
       REGEX "^#define SUITESPARSE_MAIN_VERSION|^#define SUITESPARSE_SUB_VERSION|^#define SUITESPARSE_SUBSUB_VERSION")
  string(REGEX REPLACE ".*MAIN_VERSION +([0-9]+).*" "\\1" _ss_major "${_ss_ver}")
  string(REGEX REPLACE ".*SUB_VERSION +([0-9]+).*SUBSUB.*" "\\1" _ss_minor "${_ss_ver}")
  string(REGEX REPLACE ".*SUBSUB_VERSION +([0-9]+).*" "\\1" _ss_patch "${_ss_ver}")
  set(SuiteSparse_VERSION "${_ss_major}.${_ss_minor}.${_ss_patch}")
endif()

set(_ss_helpers AMD CAMD COLAMD CCOLAMD)
foreach(lib IN LISTS _ss_helpers)
  string(TOLOWER ${lib} _lower)
  find_library(SuiteSparse_${lib}_LIBRARY NAMES ${_lower})
endforeach()

set(_ss_required SuiteSparse_INCLUDE_DIR SuiteSparse_Config_LIBRARY)
foreach(comp IN LISTS SuiteSparse_FIND_COMPONENTS)
  string(TOLOWER ${comp} _lower)
  find_library(SuiteSparse_${comp}_LIBRARY NAMES ${_lower})
  if(SuiteSparse_${comp}_LIBRARY)
    set(SuiteSparse_${comp}_FOUND TRUE)
  endif()
  list(APPEND _ss_required SuiteSparse_${comp}_LIBRARY)
endforeach()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(SuiteSparse
  REQUIRED_VARS ${_ss_required}
  VERSION_VAR SuiteSparse_VERSION
  HANDLE_COMPONENTS)

if(SuiteSparse_FOUND AND NOT TARGET SuiteSparse::Config)
  add_library(SuiteSparse::Config UNKNOWN IMPORTED)
  set_target_properties(SuiteSparse::Config PROPERTIES
    IMPORTED_LOCATION "${SuiteSparse_Config_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${SuiteSparse_INCLUDE_DIR}")
  foreach(lib IN LISTS _ss_helpers)
    if(SuiteSparse_${lib}_LIBRARY)
      add_library(SuiteSparse::${lib} UNKNOWN IMPORTED)
      set_target_properties(SuiteSparse::${lib} PROPERTIES
        IMPORTED_LOCATION "${SuiteSparse_${lib}_LIBRARY}"
        INTERFACE_LINK_LIBRARIES SuiteSparse::Config)
    endif()
  endforeach()
  foreach(comp IN LISTS SuiteSparse_FIND_COMPONENTS)
    add_library(SuiteSparse::${comp} UNKNOWN IMPORTED)
    set_target_properties(SuiteSparse::${comp} PROPERTIES
      IMPORTED_LOCATION "${SuiteSparse_${comp}_LIBRARY}"
      INTERFACE_INCLUDE_DIRECTORIES "${SuiteSparse_INCLUDE_DIR}"
      INTERFACE_LINK_LIBRARIES "SuiteSparse::AMD;SuiteSparse::CAMD;SuiteSparse::COLAMD;SuiteSparse::CCOLAMD;SuiteSparse::Config")
  endforeach()
endif()
mark_as_advanced(SuiteSparse_INCLUDE_DIR SuiteSparse_Config_LIBRARY)
