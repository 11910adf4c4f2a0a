/* One runner for every suite: `sw_tests NAME` runs suite NAME's test cases that need no data
 * beside the project, `sw_tests NAME cmu` its cases tagged SW_TEST_CMU_TAG (CTest has one entry
 * for each), `sw_tests` alone runs everything. Whatever needs data that is absent exits with
 * CTest's skip code, 77, and says so. */
#include <check.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"

Suite *sw_rotation_suite(void);
Suite *sw_bvh_suite(void);
Suite *sw_bvh_cmu_suite(void);
Suite *sw_bvh_write_suite(void);
Suite *sw_fk_suite(void);
Suite *sw_convert_suite(void);
Suite *sw_manifest_suite(void);
Suite *sw_gen_suite(void);
Suite *sw_cycle_suite(void);
Suite *sw_prepare_suite(void);
Suite *sw_dtw_suite(void);
Suite *sw_pca_suite(void);
Suite *sw_cli_suite(void);
Suite *sw_model_suite(void);
Suite *sw_svg_plot_suite(void);
Suite *sw_fit_suite(void);
Suite *sw_synth_suite(void);
Suite *sw_character_suite(void);
Suite *sw_alignment_suite(void);
Suite *sw_layout_suite(void);
Suite *sw_abi_suite(void);
Suite *sw_eval_suite(void);
Suite *sw_cmu_pipeline_suite(void);
Suite *sw_feet_suite(void);
Suite *sw_retarget_suite(void);
Suite *sw_curves_suite(void);
Suite *sw_realdata_suite(void);
Suite *sw_faults_suite(void);
Suite *sw_limits_suite(void);
Suite *sw_threads_suite(void);
int sw_test_write_model_fixture(const char *path);

/* A suite whose every test needs data beside the project names a check; run alone without its
 * data it exits with CTest's skip code, 77. */
static const struct {
    const char *name;
    Suite *(*make)(void);
    const char *(*needs)(void); /* the folder it needs, or NULL when absent; NULL: none */
} suites[] = {
    {"rotation", sw_rotation_suite}, {"bvh", sw_bvh_suite}, {"bvh_cmu", sw_bvh_cmu_suite, sw_test_cmu_dir},
    {"bvh_write", sw_bvh_write_suite}, {"fk", sw_fk_suite}, {"convert", sw_convert_suite}, {"manifest", sw_manifest_suite}, {"gen", sw_gen_suite}, {"cycle", sw_cycle_suite}, {"prepare", sw_prepare_suite},
    {"dtw", sw_dtw_suite}, {"pca", sw_pca_suite},
    {"model", sw_model_suite}, {"svg_plot", sw_svg_plot_suite}, {"fit", sw_fit_suite},
    {"synth", sw_synth_suite}, {"character", sw_character_suite}, {"layout", sw_layout_suite}, {"abi", sw_abi_suite},
    {"alignment", sw_alignment_suite},
    {"eval", sw_eval_suite}, {"cmu_pipeline", sw_cmu_pipeline_suite, sw_test_cmu_dir}, {"feet", sw_feet_suite},
    {"cli", sw_cli_suite},
    {"retarget", sw_retarget_suite},
    {"curves", sw_curves_suite}, {"realdata", sw_realdata_suite, sw_test_realdata_dir},
    {"faults", sw_faults_suite},
    {"limits", sw_limits_suite},
    {"threads", sw_threads_suite},
};

int main(int argc, char **argv) {
    if (argc == 3 && strcmp(argv[1], "--write-model-fixture") == 0) return sw_test_write_model_fixture(argv[2]);
    /* NAME cmu: the suite's tagged cases alone, skipped as a whole without the captures */
    int tagged = argc == 3 && strcmp(argv[2], SW_TEST_CMU_TAG) == 0;
    if (argc > 3 || (argc == 3 && !tagged)) {
        fprintf(stderr, "usage: sw_tests [NAME [%s]]\n", SW_TEST_CMU_TAG);
        return 2;
    }
    if (tagged && !sw_test_cmu_dir()) {
        fprintf(stderr, "SKIP %s's CMU cases: the CMU folder is absent (set SW_CMU_DIR)\n", argv[1]);
        return 77;
    }
    SRunner *runner = NULL;
    size_t count = sizeof suites / sizeof suites[0];
    for (size_t i = 0; i < count; i++) {
        if (argc > 1 && strcmp(argv[1], suites[i].name) != 0) continue;
        if (suites[i].needs && !suites[i].needs()) {
            fprintf(stderr, "SKIP suite %s: its data beside the project are absent\n", suites[i].name);
            if (argc > 1) return 77;
            continue;
        }
        if (!runner) runner = srunner_create(suites[i].make());
        else srunner_add_suite(runner, suites[i].make());
    }
    if (!runner) {
        fprintf(stderr, "sw_tests: no suite named '%s'\n", argc > 1 ? argv[1] : "");
        return 2;
    }
    if (!sw_test_temp_root_begin()) fprintf(stderr, "sw_tests: no root for temporary directories; using /tmp\n");
    if (tagged) srunner_run_tagged(runner, NULL, NULL, SW_TEST_CMU_TAG, NULL, CK_NORMAL);
    else if (argc == 2) srunner_run_tagged(runner, NULL, NULL, NULL, SW_TEST_CMU_TAG, CK_NORMAL);
    else srunner_run_all(runner, CK_NORMAL);
    int failed = srunner_ntests_failed(runner);
    srunner_free(runner);
    if (sw_test_temp_root_end() != 0) {
        fprintf(stderr, "sw_tests: temporary directories were left behind\n");
        failed++;
    }
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
