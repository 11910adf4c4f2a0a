# The install rules and the package files, for the install tree and for the build tree alike:
# - CMake: slopewalkConfig.cmake + slopewalkTargets.cmake give slopewalk::slopewalk (shared
#   runtime), slopewalk::slopewalk_static and slopewalk::slopewalk_offline; they need no
#   dependency found (the runtime links libm only; cglm is private to the sources).
#   Installed: find_package(slopewalk CONFIG) with the prefix on CMAKE_PREFIX_PATH; build
#   tree: slopewalk_DIR=<build dir>.
# - pkg-config: slopewalk.pc (shared runtime), slopewalk-static.pc (the static runtime),
#   slopewalk-offline.pc (the offline library, over the static runtime); docs/packaging.md
#   says why the static runtime has a module of its own.
include(CMakePackageConfigHelpers)

set(SW_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/slopewalk)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/slopewalkConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)

# Build tree: the targets as built, the config beside them.
export(TARGETS slopewalk slopewalk_static slopewalk_offline NAMESPACE slopewalk::
  FILE ${PROJECT_BINARY_DIR}/slopewalkTargets.cmake)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/slopewalkConfig.cmake.in
  ${PROJECT_BINARY_DIR}/slopewalkConfig.cmake
  INSTALL_DESTINATION ${PROJECT_BINARY_DIR} INSTALL_PREFIX ${PROJECT_BINARY_DIR})

# pkg-config files: each computes its prefix from its own location (${pcfiledir}), so both
# trees can move. The build tree's point at the source tree's headers and the build tree's
# libraries; the installed ones at the prefix.
# sw_write_pc_files(OUT_DIR PC_DIR INCLUDEDIR LIBDIR): the three files, written to OUT_DIR,
# for use from PC_DIR.
function(sw_write_pc_files out_dir pc_dir includedir libdir)
  file(RELATIVE_PATH SW_PC_INCLUDEDIR ${pc_dir} ${includedir})
  file(RELATIVE_PATH SW_PC_LIBDIR ${pc_dir} ${libdir})
  foreach(pc slopewalk slopewalk-static slopewalk-offline)
    configure_file(${PROJECT_SOURCE_DIR}/cmake/${pc}.pc.in ${out_dir}/${pc}.pc @ONLY)
  endforeach()
endfunction()
sw_write_pc_files(${PROJECT_BINARY_DIR} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR})
# The libraries of the build tree are in PROJECT_BINARY_DIR itself (no output directory set);
# a parent project that sets CMAKE_ARCHIVE_OUTPUT_DIRECTORY moves them, and then uses the
# CMake targets rather than these files.

if(NOT SW_INSTALL)
  return()
endif()
install(TARGETS slopewalk slopewalk_static slopewalk_offline EXPORT slopewalkTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET slopewalk_cli)
  install(TARGETS slopewalk_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(FILES include/slopewalk/slopewalk.h include/slopewalk/slopewalk_offline.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/slopewalk)
install(FILES ${SW_OFFLINE_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/slopewalk/offline)
install(EXPORT slopewalkTargets NAMESPACE slopewalk:: DESTINATION ${SW_CMAKE_INSTALL_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/slopewalkConfig.cmake.in
  ${PROJECT_BINARY_DIR}/install-files/slopewalkConfig.cmake
  INSTALL_DESTINATION ${SW_CMAKE_INSTALL_DIR})
install(FILES ${PROJECT_BINARY_DIR}/install-files/slopewalkConfig.cmake ${PROJECT_BINARY_DIR}/slopewalkConfigVersion.cmake
  DESTINATION ${SW_CMAKE_INSTALL_DIR})
# Relative to the .pc files' own directory in the prefix: a fake root stands for the prefix.
set(_sw_root /sw-prefix)
sw_write_pc_files(${PROJECT_BINARY_DIR}/install-files ${_sw_root}/${CMAKE_INSTALL_LIBDIR}/pkgconfig
  ${_sw_root}/${CMAKE_INSTALL_INCLUDEDIR} ${_sw_root}/${CMAKE_INSTALL_LIBDIR})
install(FILES ${PROJECT_BINARY_DIR}/install-files/slopewalk.pc ${PROJECT_BINARY_DIR}/install-files/slopewalk-static.pc
  ${PROJECT_BINARY_DIR}/install-files/slopewalk-offline.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
