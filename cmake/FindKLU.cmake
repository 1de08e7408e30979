# Finds SuiteSparse's KLU (Debian: libsuitesparse-dev) and defines SuiteSparse::KLU.
find_path(KLU_INCLUDE_DIR klu.h PATH_SUFFIXES suitesparse)
find_library(KLU_LIBRARY klu)
find_library(BTF_LIBRARY btf)
find_library(COLAMD_LIBRARY colamd)
find_library(KLU_AMD_LIBRARY amd)
find_library(KLU_SUITESPARSE_CONFIG_LIBRARY suitesparseconfig)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(KLU REQUIRED_VARS KLU_LIBRARY BTF_LIBRARY COLAMD_LIBRARY KLU_INCLUDE_DIR)
if(KLU_FOUND AND NOT TARGET SuiteSparse::KLU)
  add_library(SuiteSparse::KLU UNKNOWN IMPORTED)
  set_target_properties(SuiteSparse::KLU PROPERTIES
    IMPORTED_LOCATION "${KLU_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${KLU_INCLUDE_DIR}")
  foreach(lib ${BTF_LIBRARY} ${COLAMD_LIBRARY} ${KLU_AMD_LIBRARY} ${KLU_SUITESPARSE_CONFIG_LIBRARY})
    set_property(TARGET SuiteSparse::KLU APPEND PROPERTY INTERFACE_LINK_LIBRARIES "${lib}")
  endforeach()
endif()
mark_as_advanced(KLU_INCLUDE_DIR KLU_LIBRARY BTF_LIBRARY COLAMD_LIBRARY KLU_AMD_LIBRARY KLU_SUITESPARSE_CONFIG_LIBRARY)
