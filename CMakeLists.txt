cmake_minimum_required(VERSION 3.16)
project(slopewalk VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(SW_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(SW_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SW_BUILD_TESTS "Build the Check test suites and benchmarks" ON)
option(SW_BUILD_DEMO "Build the GLFW demo and the OSMesa renderer" ON)

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
# cglm is header-only for us (we never call its compiled library), so only its include path is
# taken. Its .pc file leaves libm out; every target links m itself.
pkg_check_modules(CGLM REQUIRED IMPORTED_TARGET cglm)
find_library(MATH_LIBRARY m)

# Warnings: everything we can keep clean, as errors in CI.
set(SW_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes
    -Wpointer-arith -Wcast-qual -Wwrite-strings -Wvla -Wformat=2 -Wundef -Wdouble-promotion
    -Wno-missing-field-initializers)
if(SW_WERROR)
  list(APPEND SW_WARNINGS -Werror)
endif()
if(SW_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

function(sw_target_defaults target)
  target_compile_options(${target} PRIVATE ${SW_WARNINGS})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_include_directories(${target} SYSTEM PUBLIC ${CGLM_INCLUDE_DIRS})
  if(MATH_LIBRARY)
    target_link_libraries(${target} PUBLIC ${MATH_LIBRARY})
  endif()
endfunction()

# --- the runtime: libc, libm and cglm's headers only -------------------------------------
add_library(slopewalk
  src/result.c
  src/rotation.c
  src/crc32.c
  src/model_load.c
  src/dtw_core.c
  src/walk.c
  src/character.c)
sw_target_defaults(slopewalk)
target_include_directories(slopewalk PRIVATE src)

# --- the offline library: may link the runtime, never the other way round ----------------
add_library(slopewalk_offline
  offline/error.c
  offline/skeleton.c
  offline/bvh_number.c
  offline/bvh_read.c
  offline/bvh_write.c
  offline/fk.c
  offline/gen_skeleton.c
  offline/gen_walk.c
  offline/gen_set.c
  offline/fs.c
  offline/manifest.c
  offline/model_write.c
  offline/fit.c
  offline/fit_stats.c
  offline/report.c
  offline/level_cycle.c
  offline/synth.c
  offline/svg_plot.c
  offline/cycle.c
  offline/prepare.c
  offline/dtw.c
  offline/pca.c)
sw_target_defaults(slopewalk_offline)
target_include_directories(slopewalk_offline PRIVATE offline)
target_link_libraries(slopewalk_offline PUBLIC slopewalk)

# --- the command-line tool -----------------------------------------------------------------
add_executable(slopewalk_cli
  offline/cli/main.c
  offline/cli/args.c
  offline/cli/cmd_info.c
  offline/cli/cmd_gen.c
  offline/cli/cmd_summary.c
  offline/cli/cmd_fit.c
  offline/cli/cmd_inspect.c
  offline/cli/cmd_synth.c)
set_target_properties(slopewalk_cli PROPERTIES OUTPUT_NAME slopewalk)
sw_target_defaults(slopewalk_cli)
target_include_directories(slopewalk_cli PRIVATE offline/cli)
target_link_libraries(slopewalk_cli PRIVATE slopewalk_offline)

install(TARGETS slopewalk slopewalk_offline slopewalk_cli)
install(DIRECTORY include/slopewalk DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

if(SW_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
