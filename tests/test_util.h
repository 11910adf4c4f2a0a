/* Helpers shared by the Check suites. */
#ifndef SW_TEST_UTIL_H
#define SW_TEST_UTIL_H

#include <check.h>
#include <stddef.h>

#include "slopewalk/slopewalk_offline.h"

/* The folder of real CMU captures (SW_CMU_DIR in the environment, else ../shared/data/cmu
 * beside the project), or NULL when it is absent. */
const char *sw_test_cmu_dir(void);

/* The folder of the real ramp-walking curves (SW_REALDATA_DIR in the environment, else
 * ../shared/data/camargo2021 beside the project), or NULL when it or its two files are absent. */
const char *sw_test_realdata_dir(void);

/* The Check tag of the test cases that need the CMU folder. `sw_tests NAME` runs suite NAME's
 * other cases; `sw_tests NAME cmu` runs these alone and exits with CTest's skip code, 77, when
 * the folder is absent (each is a CTest entry of its own, NAME_cmu). A case so tagged still
 * skips inside (sw_test_skip) when the whole runner runs without the data. */
#define SW_TEST_CMU_TAG "cmu"

/* Full path of a file in the CMU folder into buf; returns buf, or NULL when the folder is
 * absent. */
const char *sw_test_cmu_path(const char *file, char *buf, size_t size);

/* Prints "SKIP <what>: <why>" once per process to stderr. Check has no skip state, so a test
 * that cannot run prints this and returns, and the message is what the log shows. */
void sw_test_skip(const char *what, const char *why);

/* The names of the CMU walk files (NULL-terminated) and of every .bvh file there. */
extern const char *const sw_test_cmu_walks[];
extern const char *const sw_test_cmu_all[];

/* Fits the manifest with the default options and loads the fit's model as the runtime would
 * (sw_model_from_data); aborts the test on failure. Destroy with sw_model_destroy. */
sw_model *sw_test_fit_manifest(const char *manifest);

/* A fresh empty directory for a test that writes files: under the run's root (below) when
 * there is one, else under /tmp. Writes its path into buf and returns buf; NULL when it cannot
 * (or the path does not fit in size). */
const char *sw_test_temp_dir(char *buf, size_t size);

/* The run's root for temporary directories: the runner makes one (/tmp/sw_tests_XXXXXX) before
 * the suites run and names it in SW_TEST_TMP, which the tests' forked processes inherit, and
 * removes it with everything in it after they ran. A test whose assertion fails ends its
 * process before its own clean-up; what it left is removed with the root. NULL or nonzero:
 * the root could not be made or removed. */
const char *sw_test_temp_root_begin(void);
int sw_test_temp_root_end(void);

/* Removes a directory tree the test made (like rm -rf; nothing for "" or NULL). Returns 0 on
 * success, and prints what it could not remove. */
int sw_test_remove_dir(const char *dir);

/* A whole file as a NUL-terminated string (free it), or NULL when it cannot be read. */
char *sw_test_read_text(const char *path);

/* Asserts that dir holds the report sw_report_write makes of `fit`, by its content:
 * report.json names the fit's parameter, frames, channels, people and reference, its first
 * eigenvalue as written (%.10g), one object per sample, and its brackets balance; each of the
 * six figures is a closed <svg> with the fit's data in it (Fig. 6 a marker per sample, Fig. 8
 * a bar per component and side); index.html shows every figure and links report.json. */
void sw_test_check_report(const sw_fit *fit, const char *dir);

/* Runs the slopewalk tool with the given argument string (passed to /bin/sh), capturing its
 * stdout and stderr together into out (NUL-terminated, cut to size). Returns its exit status,
 * or -1 when it could not be run. */
int sw_test_run_cli(const char *args, char *out, size_t size);

#if defined(SW_TEST_MALLOC_WRAP)
/* Makes every later malloc of exactly `size` bytes in this process fail (return NULL), until
 * sw_test_fail_malloc(0). Check runs each test in its own process, so nothing leaks into the
 * next test. Only where the runner is linked with -Wl,--wrap=malloc (SW_TEST_MALLOC_WRAP). */
void sw_test_fail_malloc(size_t size);
/* Allocations refused since the last sw_test_fail_malloc call. */
int sw_test_malloc_failures(void);
void *__wrap_malloc(size_t size);
void *__real_malloc(size_t size);
#endif

/* A small set for fixtures that need a model on the generator's skeleton: 2 people at 0 and
 * 10 degrees, 5 s each (a fit of it takes well under a second). */
sw_gen_desc sw_test_small_set(uint64_t seed);

/* A set whose model has both sides: 3 people at -10, 0, 10 and 20 degrees, 5 s each. */
sw_gen_desc sw_test_two_sided_set(void);

/* Generates the set `gen` describes into a temporary directory, fits it, loads the model from
 * memory into *out_model and removes the directory. out_fit (optional) keeps the fit (free
 * with sw_fit_free). Aborts the process on failure (for fixtures). */
void sw_test_fit_model(const sw_gen_desc *gen, sw_fit *out_fit, sw_model **out_model);

/* Person `person`'s prepared level cycle at `slope` from the generator (sw_level_cycle_free).
 * Aborts the process on failure. */
void sw_test_level_cycle(const sw_gen_desc *gen, int person, double slope, sw_level_cycle *out);

#endif
