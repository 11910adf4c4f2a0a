pkg_check_modules(CHECK REQUIRED IMPORTED_TARGET check)

# Where the tests find the real captures beside the project (read-only, never copied in).
# SW_CMU_DIR in the environment overrides it at run time.
set(SW_CMU_DIR_DEFAULT "${PROJECT_SOURCE_DIR}/../shared/data/cmu")

# Every suite lives in check_<area>.c and exports Suite *sw_<area>_suite(void); one runner
# links them all and runs the one named on its command line; one CTest entry per suite.
set(SW_SUITES rotation bvh bvh_cmu bvh_write fk manifest gen cycle prepare dtw pca model svg_plot fit synth character eval cmu_pipeline cli faults limits)
set(SW_SUITE_SOURCES)
foreach(suite ${SW_SUITES})
  list(APPEND SW_SUITE_SOURCES check_${suite}.c)
endforeach()

add_executable(sw_tests check_main.c test_util.c ${SW_SUITE_SOURCES})
sw_target_defaults(sw_tests)
target_link_libraries(sw_tests PRIVATE slopewalk_offline PkgConfig::CHECK)
# Check's float assertions promote to long double inside its macros; tests also use POSIX
# (mkdtemp, popen) and M_PI.
target_compile_options(sw_tests PRIVATE -Wno-double-promotion)
target_compile_definitions(sw_tests PRIVATE _DEFAULT_SOURCE)
target_compile_definitions(sw_tests PRIVATE
  SW_CMU_DIR_DEFAULT="${SW_CMU_DIR_DEFAULT}"
  SW_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SW_CLI_PATH="$<TARGET_FILE:slopewalk_cli>"
  SW_FAULT_SHIM_PATH="$<TARGET_FILE:sw_fault_shim>")
add_dependencies(sw_tests slopewalk_cli sw_fault_shim)

# The faults suite's LD_PRELOAD shim: fails or stalls the file writer's system calls.
add_library(sw_fault_shim MODULE fault_shim.c)
target_compile_options(sw_fault_shim PRIVATE ${SW_WARNINGS})
target_link_libraries(sw_fault_shim PRIVATE ${CMAKE_DL_LIBS})

foreach(suite ${SW_SUITES})
  add_test(NAME ${suite} COMMAND sw_tests ${suite})
  # Check forks each test; CK_DEFAULT_TIMEOUT is per test case, in seconds.
  set_tests_properties(${suite} PROPERTIES ENVIRONMENT "CK_DEFAULT_TIMEOUT=120" TIMEOUT 900)
endforeach()

# The fuzz targets (tests/fuzz; scripts/fuzz.sh runs them long with libFuzzer) replayed once
# over their seeds and over every input that once failed (tests/data/fuzz/TARGET): a finding,
# once fixed, stays a regression test, under the sanitizers in the ASan build.
set(SW_FUZZ_TARGETS bvh model manifest model_roundtrip)
set(SW_FUZZ_SEEDS_bvh ${CMAKE_CURRENT_SOURCE_DIR}/data/bad)
set(SW_FUZZ_SEEDS_model ${CMAKE_CURRENT_SOURCE_DIR}/data/model_v1.swm)
foreach(target ${SW_FUZZ_TARGETS})
  add_executable(fuzz_replay_${target} fuzz/replay.c fuzz/fuzz_${target}.c)
  sw_target_defaults(fuzz_replay_${target})
  target_link_libraries(fuzz_replay_${target} PRIVATE slopewalk_offline)
  target_compile_definitions(fuzz_replay_${target} PRIVATE _DEFAULT_SOURCE)
  set(paths ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${target} ${SW_FUZZ_SEEDS_${target}})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/data/fuzz/${target})
    list(APPEND paths ${CMAKE_CURRENT_SOURCE_DIR}/data/fuzz/${target})
  endif()
  add_test(NAME fuzz_${target} COMMAND fuzz_replay_${target} ${paths})
endforeach()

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
target_compile_definitions(bench_bvh PRIVATE SW_CMU_DIR_DEFAULT="${SW_CMU_DIR_DEFAULT}")

# An engine's view: install, then build and run a consumer through CMake and pkg-config. Not
# under the sanitizers: the consumer is built without them.
if(NOT SW_SANITIZE)
  add_test(NAME install_consumer
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/data/model_v1.swm)
  set_tests_properties(install_consumer PROPERTIES TIMEOUT 300)
endif()
