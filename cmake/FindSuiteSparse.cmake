# FindSuiteSparse
# ---------------
# Finds the SuiteSparse libraries shipped by Debian's libsuitesparse-dev, which
# installs no CMake configuration of its own.
#
# Components: cholmod, umfpack, klu, spqr (any SuiteSparse library name).
# Imported targets: SuiteSparse::config and SuiteSparse::<component>.
# Result variables: SuiteSparse_FOUND, SuiteSparse_INCLUDE_DIR.

find_path(SuiteSparse_INCLUDE_DIR NAMES SuiteSparse_config.h
          PATH_SUFFIXES suitesparse)
find_library(SuiteSparse_config_LIBRARY NAMES suitesparseconfig)

set(_ss_required SuiteSparse_INCLUDE_DIR SuiteSparse_config_LIBRARY)
foreach(_comp IN LISTS SuiteSparse_FIND_COMPONENTS)
  find_library(SuiteSparse_${_comp}_LIBRARY NAMES ${_comp})
  if(SuiteSparse_${_comp}_LIBRARY)
    set(SuiteSparse_${_comp}_FOUND TRUE)
  endif()
  if(SuiteSparse_FIND_REQUIRED_${_comp})
    list(APPEND _ss_required SuiteSparse_${_comp}_LIBRARY)
  endif()
endforeach()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(SuiteSparse REQUIRED_VARS ${_ss_required}
                                  HANDLE_COMPONENTS)

if(SuiteSparse_FOUND AND NOT TARGET SuiteSparse::config)
  add_library(SuiteSparse::config UNKNOWN IMPORTED)
  set_target_properties(SuiteSparse::config PROPERTIES
    IMPORTED_LOCATION "${SuiteSparse_config_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${SuiteSparse_INCLUDE_DIR}")
  foreach(_comp IN LISTS SuiteSparse_FIND_COMPONENTS)
    if(SuiteSparse_${_comp}_FOUND AND NOT TARGET SuiteSparse::${_comp})
      add_library(SuiteSparse::${_comp} UNKNOWN IMPORTED)
      set_target_properties(SuiteSparse::${_comp} PROPERTIES
        IMPORTED_LOCATION "${SuiteSparse_${_comp}_LIBRARY}"
        INTERFACE_INCLUDE_DIRECTORIES "${SuiteSparse_INCLUDE_DIR}"
        INTERFACE_LINK_LIBRARIES SuiteSparse::config)
    endif()
  endforeach()
endif()
mark_as_advanced(SuiteSparse_INCLUDE_DIR SuiteSparse_config_LIBRARY)
