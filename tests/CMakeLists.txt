# Check, through its pkg-config file (Debian: check), named when it is missing.
find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(CHECK QUIET IMPORTED_TARGET check)
endif()
if(NOT CHECK_FOUND)
  message(FATAL_ERROR "slopewalk tests: the Check unit-test library was not found through pkg-config "
                      "(Debian: apt-get install check pkg-config), or configure with -DSW_BUILD_TESTS=OFF")
endif()

# Where the tests find the real captures beside the project (read-only, never copied in).
# SW_CMU_DIR in the environment overrides it at run time.
set(SW_CMU_DIR_DEFAULT "${PROJECT_SOURCE_DIR}/../shared/data/cmu")
# The real ramp-walking curves (Camargo et al. 2021) beside the project; SW_REALDATA_DIR overrides.
set(SW_REALDATA_DIR_DEFAULT "${PROJECT_SOURCE_DIR}/../shared/data/camargo2021")

# Every suite lives in check_<area>.c and exports Suite *sw_<area>_suite(void); one runner
# links them all and runs the one named on its command line; one CTest entry per suite.
set(SW_SUITES rotation bvh bvh_cmu bvh_write fk convert manifest gen cycle prepare dtw pca model svg_plot fit synth character layout abi alignment eval cmu_pipeline cli retarget curves realdata feet faults limits threads)
set(SW_SUITE_SOURCES)
foreach(suite ${SW_SUITES})
  list(APPEND SW_SUITE_SOURCES check_${suite}.c)
endforeach()

add_executable(sw_tests check_main.c test_util.c bvh_bad_cases.c individual_study.c ${SW_SUITE_SOURCES})
sw_target_defaults(sw_tests)
target_link_libraries(sw_tests PRIVATE slopewalk_offline slopewalk_offline_internal PkgConfig::CHECK)
# Check's float assertions promote to long double inside its macros; tests also use POSIX
# (mkdtemp, popen) and M_PI.
target_compile_options(sw_tests PRIVATE -Wno-double-promotion)
target_compile_definitions(sw_tests PRIVATE _DEFAULT_SOURCE)
target_compile_definitions(sw_tests PRIVATE
  SW_CMU_DIR_DEFAULT="${SW_CMU_DIR_DEFAULT}"
  SW_REALDATA_DIR_DEFAULT="${SW_REALDATA_DIR_DEFAULT}"
  SW_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SW_PROJECT_VERSION="${PROJECT_VERSION}"
  SW_CLI_PATH="$<TARGET_FILE:slopewalk_cli>"
  SW_FAULT_SHIM_PATH="$<TARGET_FILE:sw_fault_shim>")
add_dependencies(sw_tests slopewalk_cli sw_fault_shim)

# The faults suite's LD_PRELOAD shim: fails or stalls the file writer's system calls.
add_library(sw_fault_shim MODULE fault_shim.c)
target_compile_options(sw_fault_shim PRIVATE ${SW_WARNINGS})
target_link_libraries(sw_fault_shim PRIVATE ${CMAKE_DL_LIBS})
# Allocation failures on demand (sw_test_fail_malloc): with GNU-style linkers every call to
# malloc linked into the runner, the libraries' included, goes through __wrap_malloc in
# test_util.c. Where the linker cannot, the tests that need it are left out.
if(CMAKE_SYSTEM_NAME STREQUAL "Linux" AND CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  target_link_options(sw_tests PRIVATE -Wl,--wrap=malloc)
  target_compile_definitions(sw_tests PRIVATE SW_TEST_MALLOC_WRAP=1)
endif()

foreach(suite ${SW_SUITES})
  add_test(NAME ${suite} COMMAND sw_tests ${suite})
  # Check forks each test; CK_DEFAULT_TIMEOUT is per test case, in seconds.
  set_tests_properties(${suite} PROPERTIES ENVIRONMENT "CK_DEFAULT_TIMEOUT=120" TIMEOUT 900)
endforeach()
# The suites whose every test needs data beside the project exit 77 (skipped) without it.
set_tests_properties(realdata bvh_cmu cmu_pipeline PROPERTIES SKIP_RETURN_CODE 77)
# The suites' test cases on the CMU captures (tagged "cmu") run as entries of their own, which
# exit 77 (skipped) when the captures are absent; the suite's own entry runs the rest.
set(SW_CMU_CASE_SUITES bvh_write cli convert cycle fk layout prepare retarget synth)
foreach(suite ${SW_CMU_CASE_SUITES})
  add_test(NAME ${suite}_cmu COMMAND sw_tests ${suite} cmu)
  set_tests_properties(${suite}_cmu PROPERTIES ENVIRONMENT "CK_DEFAULT_TIMEOUT=120" TIMEOUT 900 SKIP_RETURN_CODE 77)
endforeach()

# The individual-differences study on a curves file prints its table (docs/evaluation.md).
add_executable(study_individual study_individual.c individual_study.c)
sw_target_defaults(study_individual)
target_link_libraries(study_individual PRIVATE slopewalk_offline)

# The fuzz targets (tests/fuzz; scripts/fuzz.sh runs them long with libFuzzer) replayed once
# over their seeds and over every input that once failed (tests/data/fuzz/TARGET): a finding,
# once fixed, stays a regression test, under the sanitizers in the ASan build.
set(SW_FUZZ_TARGETS bvh model manifest curves reference_curves model_roundtrip bind role_map)
set(SW_FUZZ_SEEDS_bvh ${CMAKE_CURRENT_SOURCE_DIR}/data/bad)
set(SW_FUZZ_SEEDS_model ${CMAKE_CURRENT_SOURCE_DIR}/data/model_v1.swm)
set(SW_FUZZ_SEEDS_curves ${CMAKE_CURRENT_SOURCE_DIR}/data/curves)
set(SW_FUZZ_SEEDS_role_map ${CMAKE_CURRENT_SOURCE_DIR}/data/roles)
foreach(target ${SW_FUZZ_TARGETS})
  add_executable(fuzz_replay_${target} fuzz/replay.c fuzz/fuzz_${target}.c)
  sw_target_defaults(fuzz_replay_${target})
  target_link_libraries(fuzz_replay_${target} PRIVATE slopewalk_offline slopewalk_offline_internal)
  target_compile_definitions(fuzz_replay_${target} PRIVATE _DEFAULT_SOURCE)
  set(paths ${SW_FUZZ_SEEDS_${target}})
  foreach(dir fuzz/corpus/${target} data/fuzz/${target})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir})
      list(APPEND paths ${CMAKE_CURRENT_SOURCE_DIR}/${dir})
    endif()
  endforeach()
  add_test(NAME fuzz_${target} COMMAND fuzz_replay_${target} ${paths})
endforeach()

# Every public header compiles on its own (it includes what it needs), twice in a row (its
# guard works), with the project's warnings: a build-time check, one object per header.
set(SW_HEADER_CHECK_SOURCES)
foreach(h slopewalk slopewalk_offline ${SW_OFFLINE_HEADER_NAMES})
  if(h STREQUAL "slopewalk" OR h STREQUAL "slopewalk_offline")
    set(include "slopewalk/${h}.h")
  else()
    set(include "slopewalk/offline/${h}.h")
  endif()
  string(REPLACE "/" "_" stem "${include}")
  set(source "${CMAKE_CURRENT_BINARY_DIR}/header_check/${stem}.c")
  file(WRITE "${source}.in" "#include \"${include}\"\n#include \"${include}\"\n")
  configure_file("${source}.in" "${source}" COPYONLY)
  list(APPEND SW_HEADER_CHECK_SOURCES "${source}")
endforeach()
add_library(sw_header_check OBJECT ${SW_HEADER_CHECK_SOURCES})
sw_target_defaults(sw_header_check)
add_dependencies(sw_tests sw_header_check)

# Benchmarks print figures; they are programs, never timed tests.
add_executable(bench_bvh bench_bvh.c)
sw_target_defaults(bench_bvh)
target_link_libraries(bench_bvh PRIVATE slopewalk_offline)
target_compile_definitions(bench_bvh PRIVATE _DEFAULT_SOURCE)

foreach(bench bench_fit bench_runtime)
  add_executable(${bench} ${bench}.c)
  sw_target_defaults(${bench})
  target_link_libraries(${bench} PRIVATE slopewalk_offline)
  target_compile_definitions(${bench} PRIVATE _DEFAULT_SOURCE SW_CMU_DIR_DEFAULT="${SW_CMU_DIR_DEFAULT}")
endforeach()
# bench_fit times the fit's reference choice through its private entry point, and the tool in
# fresh processes.
target_link_libraries(bench_fit PRIVATE slopewalk_offline_internal)
target_compile_definitions(bench_fit PRIVATE SW_CLI_PATH="$<TARGET_FILE:slopewalk_cli>")
add_dependencies(bench_fit slopewalk_cli)
target_compile_definitions(bench_bvh PRIVATE SW_CMU_DIR_DEFAULT="${SW_CMU_DIR_DEFAULT}")

# The shared library's exports, soname and header version, and the header alone as C and C++.
add_test(NAME abi_exports
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/abi_exports.sh $<TARGET_FILE:slopewalk> ${PROJECT_SOURCE_DIR}/include
          ${PROJECT_VERSION})

# The runtime's soak (docs/reliability.md): a program to run by hand at full length (10,000
# characters x 100,000 frames), and a short run in CTest. --wrap counts every malloc-family
# call of the process, the runtime's included.
add_executable(soak_runtime soak_runtime.c test_util.c)
sw_target_defaults(soak_runtime)
target_link_libraries(soak_runtime PRIVATE slopewalk_offline PkgConfig::CHECK)
target_compile_definitions(soak_runtime PRIVATE _DEFAULT_SOURCE SW_CMU_DIR_DEFAULT="${SW_CMU_DIR_DEFAULT}"
  SW_REALDATA_DIR_DEFAULT="${SW_REALDATA_DIR_DEFAULT}"
  SW_CLI_PATH="$<TARGET_FILE:slopewalk_cli>")
target_link_options(soak_runtime PRIVATE -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=free)
add_test(NAME soak_runtime_short COMMAND soak_runtime 700 3000)
set_tests_properties(soak_runtime_short PROPERTIES TIMEOUT 600)

# An engine's view, each way an engine links slopewalk (tests/consumer/run.sh): the installed
# CMake package, the build tree's package, add_subdirectory, pkg-config shared and static; and
# the configure error when cglm is missing. Then the README's engine snippet, compiled from the
# README as C and C++ and run. Not under the sanitizers: the consumers are built without them.
if(NOT SW_SANITIZE)
  foreach(mode install-cmake build-tree subdirectory pkgconfig-shared pkgconfig-static missing-cglm)
    add_test(NAME consumer_${mode}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.sh ${mode} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
              ${CMAKE_CURRENT_SOURCE_DIR}/data/model_v1.swm)
    set_tests_properties(consumer_${mode} PROPERTIES TIMEOUT 120)
  endforeach()
  add_test(NAME readme_snippet
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_snippet.sh ${PROJECT_SOURCE_DIR}/README.md
            ${PROJECT_SOURCE_DIR}/include $<TARGET_FILE:slopewalk_static> ${CMAKE_CURRENT_SOURCE_DIR}/data/model_v1.swm)
endif()
