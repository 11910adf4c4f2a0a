/* The whole pipeline on real captures (../shared/data/cmu): cycles, binding, synthesis, the
 * CMU-derived slope set (offline/eval/derive.c), a fit on three people predicting the fourth, the
 * report, and what happens to the run and the uneven-ground walk. Skips without the data. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/derive.h"
#include "slopewalk/offline/eval.h"
#include "test_util.h"

Suite *sw_cmu_pipeline_suite(void);

static char dir[64];
static sw_fit fit;
static sw_model *model;
static int fixture_ok;

#define SKIP_WITHOUT_DATA(what)                                        \
    do {                                                               \
        if (!sw_test_cmu_dir()) {                                      \
            sw_test_skip(what, "../shared/data/cmu is absent");        \
            return;                                                    \
        }                                                              \
        ck_assert_msg(fixture_ok, "the fixture (derive + fit) failed"); \
    } while (0)

/* Once: the derived set at 0, 10, 20 deg, and one fit on people 35, 37 and 38 (39 is left
 * out: it is the person predicted below; every other test only needs a CMU-fitted model). */
static void setup(void) {
    const char *cmu = sw_test_cmu_dir();
    if (!cmu || !sw_test_temp_dir(dir, sizeof dir)) return;
    static const double slopes[] = {0.0, 10.0, 20.0};
    sw_derive_desc d = {0};
    d.cmu_dir = cmu;
    d.slope_count = 3;
    d.slopes = slopes;
    sw_error err;
    if (sw_derive_write_set(&d, dir, NULL, &err) != SW_OK) {
        sw_error_print(&err, stderr);
        return;
    }
    char train[128];
    snprintf(train, sizeof train, "%s/train.tsv", dir);
    FILE *f = fopen(train, "w");
    if (!f) return;
    fputs("subject\tslope_deg\tpath\n", f);
    for (int p = 0; p < 3; p++)
        for (int s = 0; s < 3; s++)
            fprintf(f, "%s\t%g\ts%s_%g.bvh\n", sw_derive_cmu_sources[p].subject, slopes[s],
                    sw_derive_cmu_sources[p].subject, slopes[s]);
    fclose(f);
    if (sw_fit_run(train, NULL, &fit, &err) != SW_OK) {
        sw_error_print(&err, stderr);
        return;
    }
    sw_model_data data;
    sw_fit_model_data(&fit, &data);
    fixture_ok = sw_model_from_data(&data, NULL, &model, &err) == SW_OK;
}

static void teardown(void) {
    sw_model_destroy(model);
    sw_fit_free(&fit);
    sw_test_remove_dir(dir);
}

static void read_cmu(const char *name, sw_bvh *out) {
    char path[1024];
    sw_error err;
    ck_assert_ptr_nonnull(sw_test_cmu_path(name, path, sizeof path));
    ck_assert_msg(sw_bvh_read_file(path, NULL, out, &err) == SW_OK, "%s: %s", name, err.message);
}

/* Every real walk: contacts found, every cycle 0.8-1.5 s (the walks' cadence; docs/cycles.md),
 * and the runtime binds its level cycle to the CMU-fitted model. */
START_TEST(every_walk_has_cycles_and_binds) {
    SKIP_WITHOUT_DATA("walk cycles and binding");
    for (int i = 0; sw_test_cmu_walks[i]; i++) {
        sw_bvh bvh;
        read_cmu(sw_test_cmu_walks[i], &bvh);
        sw_gait gait;
        sw_error err;
        ck_assert_msg(sw_gait_find(&bvh, NULL, &gait, &err) == SW_OK, "%s: %s", sw_test_cmu_walks[i], err.message);
        ck_assert_int_ge(gait.contact_count, 2);
        for (int c = 0; c + 1 < gait.contact_count; c++) {
            double t = (gait.contacts[c + 1] - gait.contacts[c]) * bvh.frame_time;
            ck_assert_msg(t >= 0.8 && t <= 1.5, "%s: cycle %d lasts %.3f s", sw_test_cmu_walks[i], c, t);
        }
        sw_gait_free(&gait);
        sw_level_cycle cycle;
        ck_assert_int_eq(sw_level_cycle_from_bvh(&bvh, NULL, 1.0, &cycle, &err), SW_OK);
        sw_walk_desc bind = sw_level_cycle_walk_desc(&cycle);
        sw_character_desc cd = {0};
        cd.bind = &bind;
        sw_character *ch = NULL;
        ck_assert_msg(sw_character_create(model, &cd, &ch) == SW_OK, "%s does not bind", sw_test_cmu_walks[i]);
        sw_character_update(ch, 1.0f / 120.0f, 10.0f);
        sw_character_destroy(ch);
        sw_level_cycle_free(&cycle);
        sw_bvh_free(&bvh);
    }
}
END_TEST

/* Every real walk through sw_synth at 10 deg: a BVH that the reader reads back to the same
 * layout and, to the 9 significant digits written, the same values. */
START_TEST(synth_of_every_walk_reads_back) {
    SKIP_WITHOUT_DATA("synth write and read back");
    char path[128];
    snprintf(path, sizeof path, "%s/synth.bvh", dir);
    for (int i = 0; sw_test_cmu_walks[i]; i++) {
        sw_bvh level, walk, back;
        read_cmu(sw_test_cmu_walks[i], &level);
        sw_synth_options so = {0};
        so.slope = 10;
        so.cycles = 2;
        sw_synth_result res;
        sw_error err;
        ck_assert_msg(sw_synth(model, &level, &so, &walk, &res, &err) == SW_OK, "%s: %s", sw_test_cmu_walks[i],
                      err.message);
        ck_assert(!res.clamped);
        ck_assert(res.cycle_duration > res.own_duration); /* uphill takes longer */
        ck_assert_int_eq(sw_bvh_write_file(&walk, path, NULL, &err), SW_OK);
        ck_assert_int_eq(sw_bvh_read_file(path, NULL, &back, &err), SW_OK);
        ck_assert_int_eq(back.frame_count, walk.frame_count);
        ck_assert_int_eq(back.skeleton.channel_count, 132);
        for (size_t v = 0; v < (size_t)walk.frame_count * 132; v++)
            ck_assert(fabs(back.values[v] - walk.values[v]) <= 1e-8 * fmax(1.0, fabs(walk.values[v])));
        sw_bvh_free(&back);
        sw_bvh_free(&walk);
        sw_bvh_free(&level);
    }
}
END_TEST

/* Fit on 35, 37, 38; predict 39 at 10 and 20 deg from its level walk. The margin: the method's
 * leg error is at most 0.75 x the unchanged walk's at each slope (measured: 1.97 vs 2.95 deg at
 * 10, 2.11 vs 4.81 at 20, ratios 0.67 and 0.44), and its error over all channels is below the
 * unchanged walk's (2.14 vs 2.48, 2.96 vs 3.63). Why not more: at 10 deg the
 * derived change (a few degrees) is of the size of the difference between two real cycles of
 * one person (39's slope walks come from other captures than its level walk), which no
 * predictor removes; the unchanged walk carries that noise too, so the margin is over it. */
START_TEST(fit_on_three_predicts_the_fourth) {
    SKIP_WITHOUT_DATA("predict the fourth person");
    sw_eval_fold *fold = NULL;
    sw_error err;
    ck_assert_int_eq(sw_eval_fold_create(&fit, NULL, &fold, &err), SW_OK);
    char level_path[128], path[128];
    snprintf(level_path, sizeof level_path, "%s/s39_0.bvh", dir);
    sw_bvh level;
    ck_assert_int_eq(sw_bvh_read_file(level_path, NULL, &level, &err), SW_OK);
    for (int v = 10; v <= 20; v += 10) {
        snprintf(path, sizeof path, "%s/s39_%d.bvh", dir, v);
        sw_eval_row row;
        ck_assert_msg(sw_eval_fold_predict(fold, &level, level_path, path, v, &row, &err) == SW_OK, "%s", err.message);
        const sw_eval_errors *m = &row.errors[SW_EVAL_METHOD], *u = &row.errors[SW_EVAL_UNCHANGED];
        fprintf(stderr, "cmu_pipeline: 39 at %d deg: legs %.2f vs %.2f deg unchanged, all %.2f vs %.2f, cycle %.1f vs %.1f %%\n",
                v, m->rms_legs_deg, u->rms_legs_deg, m->rms_all_deg, u->rms_all_deg, m->cycle_err_pct, u->cycle_err_pct);
        ck_assert_msg(m->rms_legs_deg <= 0.75 * u->rms_legs_deg, "at %d: legs %.2f vs %.2f", v, m->rms_legs_deg,
                      u->rms_legs_deg);
        ck_assert(m->rms_all_deg < u->rms_all_deg);
    }
    sw_bvh_free(&level);
    sw_eval_fold_free(fold);
}
END_TEST

START_TEST(report_comes_out) {
    SKIP_WITHOUT_DATA("the report on CMU data");
    char report[128];
    snprintf(report, sizeof report, "%s/report", dir);
    sw_error err;
    ck_assert_msg(sw_report_write(&fit, report, &err) == SW_OK, "%s", err.message);
    sw_test_check_report(&fit, report); /* 9 samples of 3 people: the fit's numbers in every file */
    ck_assert_int_eq(fit.sample_count, 9);
}
END_TEST

/* The run 35_17 (168 frames, ~3 m/s): one right contact in the clip, so no cycle: every entry
 * point says so with SW_ERROR_FRAME_MISMATCH and the file's name; nothing is made up. */
START_TEST(the_run_is_refused_with_a_message) {
    SKIP_WITHOUT_DATA("35_17 (run)");
    sw_bvh run;
    read_cmu("35_17", &run);
    sw_error err;
    sw_cycle_options co = {NULL, NULL, 0, "35_17.bvh"};
    sw_gait gait;
    ck_assert_int_eq(sw_gait_find(&run, &co, &gait, &err), SW_ERROR_FRAME_MISMATCH);
    ck_assert_msg(strstr(err.message, "right-foot contact, a cycle needs 2"), "%s", err.message);
    sw_synth_options so = {0};
    so.slope = 10;
    so.name = "35_17.bvh";
    sw_bvh out;
    ck_assert_int_eq(sw_synth(model, &run, &so, &out, NULL, &err), SW_ERROR_FRAME_MISMATCH);
    ck_assert_ptr_nonnull(strstr(err.file, "35_17.bvh"));
    ck_assert_int_eq(out.frame_count, 0);
    sw_bvh derived;
    ck_assert_int_eq(sw_derive_walk(&run, "35", 10, &derived, &err), SW_ERROR_FRAME_MISMATCH);
    sw_bvh_free(&run);
}
END_TEST

/* The uneven-ground walk 36_01: still a walk (cycles found, 1.1-1.6 s), so the method takes it
 * as level walking: it binds and plays at a slope like any other, to a finite BVH. */
START_TEST(the_uneven_walk_is_taken_as_a_walk) {
    SKIP_WITHOUT_DATA("36_01 (uneven ground)");
    sw_bvh walk, out;
    read_cmu("36_01", &walk);
    sw_error err;
    sw_gait gait;
    ck_assert_int_eq(sw_gait_find(&walk, NULL, &gait, &err), SW_OK);
    ck_assert_int_ge(gait.contact_count, 2);
    for (int c = 0; c + 1 < gait.contact_count; c++) {
        double t = (gait.contacts[c + 1] - gait.contacts[c]) * walk.frame_time;
        ck_assert_msg(t >= 1.0 && t <= 1.7, "cycle %d lasts %.3f s", c, t);
    }
    sw_gait_free(&gait);
    sw_synth_options so = {0};
    so.slope = 10;
    sw_synth_result res;
    ck_assert_int_eq(sw_synth(model, &walk, &so, &out, &res, &err), SW_OK);
    for (size_t v = 0; v < (size_t)out.frame_count * 132; v++) ck_assert(isfinite(out.values[v]));
    ck_assert(res.cycle_duration > res.own_duration);
    sw_bvh_free(&out);
    sw_bvh_free(&walk);
}
END_TEST

/* The transform itself: identity at 0; at 10 deg longer, with more knee flexion and forward
 * lean on average; refused, with the joint named, on another skeleton. */
START_TEST(derive_does_what_it_says) {
    SKIP_WITHOUT_DATA("the derive transform");
    sw_bvh level, flat, up, other;
    read_cmu("35_01", &level);
    sw_error err;
    ck_assert_int_eq(sw_derive_walk(&level, "35", 0, &flat, &err), SW_OK);
    ck_assert_int_eq(flat.frame_count, level.frame_count);
    ck_assert_int_eq(memcmp(flat.values, level.values, (size_t)level.frame_count * 132 * sizeof(double)), 0);
    ck_assert_int_eq(sw_derive_walk(&level, "35", 10, &up, &err), SW_OK);
    sw_derive_gains g;
    sw_derive_gains_of("35", &g);
    ck_assert(g.knee >= 0.7 && g.knee <= 1.3 && g.cycle >= 0.7 && g.cycle <= 1.3);
    int walking = level.frame_count - 4; /* the T-pose and blend (frames 0-3) are kept */
    int expected = 4 + 1 + (int)lround((walking - 1) * (1 + SW_DERIVE_CYCLE * g.cycle * 10));
    ck_assert_int_eq(up.frame_count, expected);
    int shin = sw_skeleton_find_joint(&level.skeleton, "rShin"), abdomen = sw_skeleton_find_joint(&level.skeleton, "abdomen");
    int knee = level.skeleton.joints[shin].first_channel + 1, lean = level.skeleton.joints[abdomen].first_channel + 1;
    double k0 = 0, k1 = 0, l0 = 0, l1 = 0;
    for (int f = 4; f < level.frame_count; f++) {
        k0 += level.values[(size_t)f * 132 + (size_t)knee] / (level.frame_count - 4);
        l0 += level.values[(size_t)f * 132 + (size_t)lean] / (level.frame_count - 4);
    }
    for (int f = 4; f < up.frame_count; f++) {
        k1 += up.values[(size_t)f * 132 + (size_t)knee] / (up.frame_count - 4);
        l1 += up.values[(size_t)f * 132 + (size_t)lean] / (up.frame_count - 4);
    }
    /* the mean offsets at 10 deg: knee >= 10 x 0.7 x (0.15 + bumps) > 1.5, lean 10 x 0.3 x g */
    ck_assert_msg(k1 - k0 > 1.5, "knee %.2f -> %.2f", k0, k1);
    ck_assert_double_eq_tol(l1 - l0, 10 * SW_DERIVE_TRUNK * g.trunk, 0.05);
    sw_bvh_free(&up);
    read_cmu("131_01_max", &other);
    ck_assert_int_eq(sw_derive_walk(&other, "131", 10, &up, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_ptr_nonnull(strstr(err.message, "'rThigh'"));
    sw_bvh_free(&other);
    sw_bvh_free(&flat);
    sw_bvh_free(&level);
}
END_TEST

Suite *sw_cmu_pipeline_suite(void) {
    Suite *s = suite_create("cmu_pipeline");
    TCase *tc = tcase_create("cmu_pipeline");
    tcase_add_unchecked_fixture(tc, setup, teardown);
    tcase_set_timeout(tc, 300);
    tcase_add_test(tc, every_walk_has_cycles_and_binds);
    tcase_add_test(tc, synth_of_every_walk_reads_back);
    tcase_add_test(tc, fit_on_three_predicts_the_fourth);
    tcase_add_test(tc, report_comes_out);
    tcase_add_test(tc, the_run_is_refused_with_a_message);
    tcase_add_test(tc, the_uneven_walk_is_taken_as_a_walk);
    tcase_add_test(tc, derive_does_what_it_says);
    suite_add_tcase(s, tc);
    return s;
}
