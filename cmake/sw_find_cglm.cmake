# Finds cglm's headers for the libraries' own sources: SW_CGLM_INCLUDE_DIR. cglm is used
# header-only (its compiled library is never linked) and appears in no installed header, so
# nothing here reaches a consumer of the package.
# Where it looks: cglm's own CMake package (upstream installs cglmConfig.cmake), then the
# include directories of its pkg-config file when pkg-config is there (Debian ships only the
# .pc), then the compiler's default paths. -DSW_CGLM_INCLUDE_DIR=... overrides all three.
if(NOT SW_CGLM_INCLUDE_DIR)
  set(_sw_cglm_hints)
  find_package(cglm CONFIG QUIET)
  foreach(_sw_cglm_target cglm::headers cglm::cglm)
    if(TARGET ${_sw_cglm_target})
      get_target_property(_sw_dirs ${_sw_cglm_target} INTERFACE_INCLUDE_DIRECTORIES)
      if(_sw_dirs)
        list(APPEND _sw_cglm_hints ${_sw_dirs})
      endif()
    endif()
  endforeach()
  find_package(PkgConfig QUIET)
  if(PKG_CONFIG_FOUND)
    pkg_check_modules(SW_PC_CGLM QUIET cglm)
    list(APPEND _sw_cglm_hints ${SW_PC_CGLM_INCLUDE_DIRS})
  endif()
  find_path(SW_CGLM_INCLUDE_DIR cglm/cglm.h HINTS ${_sw_cglm_hints}
            DOC "directory holding cglm/cglm.h (slopewalk uses cglm's headers only)")
endif()
if(NOT SW_CGLM_INCLUDE_DIR OR NOT EXISTS "${SW_CGLM_INCLUDE_DIR}/cglm/cglm.h")
  message(FATAL_ERROR "slopewalk: cglm was not found (its header cglm/cglm.h is needed to build "
                      "the libraries; consumers of an installed slopewalk do not need it). Install it "
                      "(Debian: apt-get install libcglm-dev) or pass -DSW_CGLM_INCLUDE_DIR=DIR.")
endif()
