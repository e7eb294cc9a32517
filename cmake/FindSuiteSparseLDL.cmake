# Finds SuiteSparse's LDL and AMD (Debian's libsuitesparse-dev ships no CMake package for them).
# Defines the imported targets SuiteSparse::LDL and SuiteSparse::AMD.
find_path(SuiteSparse_INCLUDE_DIR ldl.h PATH_SUFFIXES suitesparse)
find_library(SuiteSparse_LDL_LIBRARY NAMES ldl)
find_library(SuiteSparse_AMD_LIBRARY NAMES amd)
find_library(SuiteSparse_CONFIG_LIBRARY NAMES suitesparseconfig)

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(SuiteSparseLDL
  REQUIRED_VARS SuiteSparse_INCLUDE_DIR SuiteSparse_LDL_LIBRARY SuiteSparse_AMD_LIBRARY SuiteSparse_CONFIG_LIBRARY)

if(SuiteSparseLDL_FOUND AND NOT TARGET SuiteSparse::LDL)
  add_library(SuiteSparse::Config UNKNOWN IMPORTED)
  set_target_properties(SuiteSparse::Config PROPERTIES
    IMPORTED_LOCATION "${SuiteSparse_CONFIG_LIBRARY}" INTERFACE_INCLUDE_DIRECTORIES "${SuiteSparse_INCLUDE_DIR}")
  add_library(SuiteSparse::AMD UNKNOWN IMPORTED)
  set_target_properties(SuiteSparse::AMD PROPERTIES
    IMPORTED_LOCATION "${SuiteSparse_AMD_LIBRARY}" INTERFACE_LINK_LIBRARIES SuiteSparse::Config)
  add_library(SuiteSparse::LDL UNKNOWN IMPORTED)
  set_target_properties(SuiteSparse::LDL PROPERTIES
    IMPORTED_LOCATION "${SuiteSparse_LDL_LIBRARY}" INTERFACE_LINK_LIBRARIES SuiteSparse::Config)
endif()
mark_as_advanced(SuiteSparse_INCLUDE_DIR SuiteSparse_LDL_LIBRARY SuiteSparse_AMD_LIBRARY SuiteSparse_CONFIG_LIBRARY)
