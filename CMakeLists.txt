cmake_minimum_required(VERSION 3.16)
project(slopewalk VERSION 0.2.0 LANGUAGES C)

# Used through add_subdirectory or FetchContent, the project builds its libraries only: its
# tests, demo and the cache's build type are the top-level project's business.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(SW_TOP_LEVEL ON)
else()
  set(SW_TOP_LEVEL OFF)
endif()

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(SW_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(SW_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(SW_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SW_BUILD_TESTS "Build the Check test suites and benchmarks" ${SW_TOP_LEVEL})
option(SW_BUILD_DEMO "Build the GLFW demo and the OSMesa renderer" ${SW_TOP_LEVEL})
option(SW_BUILD_CLI "Build the slopewalk command-line tool" ON)
option(SW_INSTALL "Generate the install rules and the package files" ${SW_TOP_LEVEL})

include(GNUInstallDirs)
# cglm: headers only, and only inside the libraries' own sources (never in an installed
# header), so consumers of the installed package need no cglm.
include(${PROJECT_SOURCE_DIR}/cmake/sw_find_cglm.cmake)

# Warnings: everything we can keep clean, as errors in CI.
set(SW_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes
    -Wpointer-arith -Wcast-qual -Wwrite-strings -Wvla -Wformat=2 -Wundef -Wdouble-promotion
    -Wno-missing-field-initializers)
if(SW_WERROR)
  list(APPEND SW_WARNINGS -Werror)
endif()
if(SW_SANITIZE)
  # float-cast-overflow: a float beyond an int's range cast to int (GCC leaves it out of
  # -fsanitize=undefined; clang has it there).
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()
option(SW_SANITIZE_THREAD "Build with ThreadSanitizer (scripts/tsan.sh; not with SW_SANITIZE)" OFF)
if(SW_SANITIZE_THREAD)
  if(SW_SANITIZE)
    message(FATAL_ERROR "SW_SANITIZE_THREAD and SW_SANITIZE exclude each other")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

function(sw_target_defaults target)
  target_compile_options(${target} PRIVATE ${SW_WARNINGS})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_include_directories(${target} SYSTEM PRIVATE ${SW_CGLM_INCLUDE_DIR})
  target_link_libraries(${target} PUBLIC m) # by name, so exported targets stay relocatable
endfunction()

# --- the runtime: libc, libm and cglm's headers (private) only -------------------------------------
# Built twice, shared (slopewalk::slopewalk) and static (slopewalk::slopewalk_static), for
# engines that link either way. The offline side links the static one: it also uses the
# runtime's private shared pieces (the DTW core, the model format).
set(SW_RUNTIME_SOURCES
  src/result.c
  src/allocator.c
  src/rotation.c
  src/angle.c
  src/crc32.c
  src/model_load.c
  src/layout.c
  src/dtw_core.c
  src/gait_events.c
  src/registration.c
  src/loop.c
  src/legs.c
  src/walk.c
  src/character.c
  src/contacts.c
  src/foot_ik.c)
add_library(slopewalk SHARED ${SW_RUNTIME_SOURCES})
add_library(slopewalk_static STATIC ${SW_RUNTIME_SOURCES})
# While the major version is 0 every minor version may break the ABI, so the soname carries
# MAJOR.MINOR (libslopewalk.so.0.2); from 1.0 on, MAJOR alone.
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(SW_SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
else()
  set(SW_SOVERSION ${PROJECT_VERSION_MAJOR})
endif()
set_target_properties(slopewalk PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${SW_SOVERSION})
set_target_properties(slopewalk_static PROPERTIES OUTPUT_NAME slopewalk POSITION_INDEPENDENT_CODE ON)
# Only what slopewalk.h marks SW_API is exported; the sw__ helpers the files share stay inside.
# SW_BUILD_SHARED selects dllexport on Windows; users of the static library get SW_STATIC.
target_compile_definitions(slopewalk PRIVATE SW_BUILD_SHARED)
target_compile_definitions(slopewalk_static PUBLIC SW_STATIC)
foreach(t slopewalk slopewalk_static)
  sw_target_defaults(${t})
  target_include_directories(${t} PRIVATE src src/shared)
  set_target_properties(${t} PROPERTIES C_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
endforeach()
# The per-frame loops (character.c, the foot IK) vectorise at -O3 and not at -O2 with GCC 12: about 1.6x
# fewer ns per character-frame in bench_runtime.
set_source_files_properties(src/character.c src/foot_ik.c src/legs.c PROPERTIES COMPILE_OPTIONS "$<$<NOT:$<CONFIG:Debug>>:-O3>")
# The PCA's Krylov products (offline/fit/pca.c) vectorise at -O3: about 1.5x faster at 300
# samples. -O3 keeps IEEE semantics (no reassociation, no contraction in ISO C mode), so the
# dense path's results are bit-identical to -O2's.
set_source_files_properties(offline/fit/pca.c PROPERTIES COMPILE_OPTIONS "$<$<NOT:$<CONFIG:Debug>>:-O3>")
add_library(slopewalk::slopewalk ALIAS slopewalk)
add_library(slopewalk::slopewalk_static ALIAS slopewalk_static)

# The runtime's private headers that the offline side shares (src/shared: the DTW core, the
# model file's layout, the angle helpers), so that the fit and binding compute alike and the
# writer and the loader agree byte for byte. Never installed: engines see slopewalk.h only.
add_library(slopewalk_internal INTERFACE)
target_include_directories(slopewalk_internal INTERFACE ${PROJECT_SOURCE_DIR}/src/shared)

# --- the offline library: may link the runtime, never the other way round ----------------
# Its public headers: one per area, under the umbrella include/slopewalk/slopewalk_offline.h.
set(SW_OFFLINE_HEADER_NAMES error bvh manifest model_write model_check json curves motion convert retarget gen dtw pca fit
  synth derive eval stages realism report feet)
set(SW_OFFLINE_HEADERS)
foreach(h ${SW_OFFLINE_HEADER_NAMES})
  list(APPEND SW_OFFLINE_HEADERS ${PROJECT_SOURCE_DIR}/include/slopewalk/offline/${h}.h)
endforeach()
add_library(slopewalk_offline STATIC
  offline/io/error.c
  offline/io/fs.c
  offline/io/atomic_file.c
  offline/io/finite.c
  offline/io/skeleton.c
  offline/io/bvh_number.c
  offline/io/bvh_read.c
  offline/io/bvh_write.c
  offline/io/manifest.c
  offline/io/json.c
  offline/io/json_read.c
  offline/io/gait_curves.c
  offline/io/reference_curves.c
  offline/io/model_write.c
  offline/io/model_check.c
  offline/motion/fk.c
  offline/motion/cycle.c
  offline/motion/gait_contacts.c
  offline/motion/prepare.c
  offline/motion/level_cycle.c
  offline/motion/up_axis.c
  offline/motion/bvh_edit.c
  offline/retarget/role_names.c
  offline/retarget/role_map.c
  offline/retarget/roles.c
  offline/retarget/anatomy.c
  offline/retarget/transfer.c
  offline/retarget/retarget.c
  offline/retarget/clip.c
  offline/gen/gen_desc.c
  offline/gen/gen_skeleton.c
  offline/gen/gen_walk.c
  offline/gen/gen_set.c
  offline/gen/gen_variant.c
  offline/gen/curve_walk.c
  offline/gen/gen_curves.c
  offline/gen/gen_calibrate.c
  offline/gen/gen_calibration.c
  offline/fit/dtw.c
  offline/fit/pca.c
  offline/fit/fit.c
  offline/fit/reference.c
  offline/fit/fit_stats.c
  offline/fit/clip_cycle.c
  offline/fit/align.c
  offline/eval/synth.c
  offline/eval/plant.c
  offline/eval/feet.c
  offline/eval/derive.c
  offline/eval/eval.c
  offline/eval/eval_shape.c
  offline/eval/eval_variants.c
  offline/eval/eval_stages.c
  offline/eval/transfer_eval.c
  offline/eval/level_walk.c
  offline/eval/realism.c
  offline/report/report.c
  offline/report/svg_plot.c
  offline/report/realism_report.c)
sw_target_defaults(slopewalk_offline)
set_target_properties(slopewalk_offline PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(slopewalk_offline PUBLIC slopewalk_static)
add_library(slopewalk::slopewalk_offline ALIAS slopewalk_offline)

# The offline library's private headers (offline/<area>/*.h, included as "area/name.h"), for
# the library itself and for the tests that check its internals. Never installed.
add_library(slopewalk_offline_internal INTERFACE)
target_include_directories(slopewalk_offline_internal INTERFACE ${PROJECT_SOURCE_DIR}/offline)
target_link_libraries(slopewalk_offline_internal INTERFACE slopewalk_internal)
# By include path rather than by linking the INTERFACE targets, so that the exported targets
# (installed and build tree) reference no target outside their export set.
target_include_directories(slopewalk_offline PRIVATE ${PROJECT_SOURCE_DIR}/offline ${PROJECT_SOURCE_DIR}/src/shared)

# --- the command-line tool -----------------------------------------------------------------
if(SW_BUILD_CLI)
  add_executable(slopewalk_cli
    offline/cli/main.c
    offline/cli/args.c
    offline/cli/cmd_info.c
    offline/cli/cmd_gen.c
    offline/cli/cmd_summary.c
    offline/cli/cmd_fit.c
    offline/cli/cmd_inspect.c
    offline/cli/cmd_synth.c
    offline/cli/cmd_eval.c
  offline/cli/cmd_feet.c
    offline/cli/cmd_compare.c
    offline/cli/cmd_convert.c
    offline/cli/cmd_retarget.c
    offline/cli/read_clip.c)
  set_target_properties(slopewalk_cli PROPERTIES OUTPUT_NAME slopewalk)
  sw_target_defaults(slopewalk_cli)
  target_include_directories(slopewalk_cli PRIVATE offline/cli)
  target_link_libraries(slopewalk_cli PRIVATE slopewalk_offline)
endif()

include(${PROJECT_SOURCE_DIR}/cmake/sw_package.cmake)

if(SW_BUILD_TESTS)
  if(NOT SW_BUILD_CLI)
    message(FATAL_ERROR "slopewalk: the tests run the command-line tool: SW_BUILD_TESTS needs SW_BUILD_CLI")
  endif()
  enable_testing()
  add_subdirectory(tests)
endif()
if(SW_BUILD_DEMO)
  add_subdirectory(demo)
endif()
