/* The evaluation (offline/eval/eval.c, docs/evaluation.md) on a small generated set: the method
 * beats the unchanged level walk by a stated margin, the JSON has its keys, --holdout and bad
 * arguments behave. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/eval.h"
#include "test_util.h"

Suite *sw_eval_suite(void);

static char dir[64], manifest[128];
static sw_eval_report report, paper;
static int fixture_ok;
static char out[1 << 17];

/* One generated set (4 people x 0, 10, 20 deg x 8 s) and one full evaluation, shared. */
static void setup(void) {
    static const double slopes[] = {0.0, 10.0, 20.0};
    sw_gen_desc d = {0};
    d.people = 4;
    d.slope_count = 3;
    d.slopes_deg = slopes;
    d.duration_s = 8;
    d.write_contacts = 1; /* the true heel strikes beside every walk: the fits and the true-phase table use them */
    sw_error err;
    if (!sw_test_temp_dir(dir, sizeof dir)) return;
    snprintf(manifest, sizeof manifest, "%s/manifest.tsv", dir);
    if (sw_gen_write_set(&d, dir, NULL, &err) != SW_OK) return;
    sw_eval_options o = {0};
    o.fit.alignment = SW_FIT_ALIGNMENT_DTW;
    o.fit.slope_walks = SW_FIT_SLOPE_WALKS_DIRECT;
    o.fit.cycles = SW_FIT_CYCLES_MEDOID;
    fixture_ok = sw_eval_run(manifest, NULL, &report, &err) == SW_OK && sw_eval_run(manifest, &o, &paper, &err) == SW_OK;
    if (!fixture_ok) sw_error_print(&err, stderr);
}

static void teardown(void) {
    sw_eval_report_free(&report);
    sw_eval_report_free(&paper);
    sw_test_remove_dir(dir);
}

START_TEST(every_person_and_slope_is_evaluated) {
    ck_assert(fixture_ok);
    ck_assert_str_eq(report.parameter, "slope_deg");
    ck_assert_int_eq(report.fold_count, 4);
    ck_assert_int_eq(report.interpolation.row_count, 8); /* 4 people x (10, 20) */
    ck_assert_int_eq(report.interpolation.summary_count, 2);
    ck_assert_double_eq(report.interpolation.summary[0].value, 10);
    ck_assert_double_eq(report.interpolation.summary[1].value, 20);
    ck_assert_int_eq(report.interpolation.summary[1].count, 4);
    ck_assert(report.has_extrapolation);
    ck_assert_double_eq(report.extrapolation_value, 20);
    ck_assert_int_eq(report.extrapolation.row_count, 4);
    for (int i = 0; i < report.interpolation.row_count; i++)
        for (int k = 0; k < SW_EVAL_KIND_COUNT; k++) {
            const sw_eval_errors *e = &report.interpolation.rows[i].errors[k];
            ck_assert(isfinite(e->rms_all_deg) && e->rms_all_deg >= 0);
            ck_assert(isfinite(e->rms_legs_deg) && e->rms_legs_deg >= 0);
            ck_assert(isfinite(e->cycle_err_pct) && e->cycle_err_pct >= 0);
        }
}
END_TEST

/* The margin: for every left-out person and slope, the method's joint-angle errors (legs and
 * all channels) are at most 0.6 of the unchanged level walk's. The unchanged error is the
 * slope's whole effect; the method's is at least what is individual in a person's response,
 * which the generator draws with the spread real people show (gen_calibration.h): the
 * oracle of the true-phase table (the others' mean difference with perfect alignment) leaves
 * 0.34-0.37 of the unchanged leg error here, and the method, through its DTW, measured at
 * most 0.54 (all channels, p4 at 10 deg). 0.6 leaves room for the generator's cycle-to-cycle
 * noise and fails a method that learnt less than 40 % of the change. The cycle: a person's own
 * lengthening is theirs (real people's differ by tens of percent at 10 deg), so the method's
 * cycle error is held on the per-slope means to the people's mean ratio, the mean-delta
 * baseline's (within 1.5 points; measured 4.9 vs 5.2 % at 10 deg, 7.2 vs 7.2 % at 20), and
 * below the unchanged walk's. */
START_TEST(method_beats_the_unchanged_walk_at_every_slope) {
    ck_assert(fixture_ok);
    for (int i = 0; i < report.interpolation.row_count; i++) {
        const sw_eval_row *row = &report.interpolation.rows[i];
        const sw_eval_errors *m = &row->errors[SW_EVAL_METHOD], *u = &row->errors[SW_EVAL_UNCHANGED];
        ck_assert_msg(m->rms_legs_deg <= 0.6 * u->rms_legs_deg, "%s at %g: legs %.2f vs %.2f", row->person, row->value,
                      m->rms_legs_deg, u->rms_legs_deg);
        ck_assert_msg(m->rms_all_deg <= 0.6 * u->rms_all_deg, "%s at %g: all %.2f vs %.2f", row->person, row->value,
                      m->rms_all_deg, u->rms_all_deg);
    }
    for (int s = 0; s < report.interpolation.summary_count; s++) {
        const sw_eval_row *row = &report.interpolation.summary[s];
        double m = row->errors[SW_EVAL_METHOD].cycle_err_pct, d = row->errors[SW_EVAL_MEAN_DELTA].cycle_err_pct;
        ck_assert_msg(fabs(m - d) <= 1.5 && m < row->errors[SW_EVAL_UNCHANGED].cycle_err_pct,
                      "at %g: cycle %.2f %% vs %.2f %% (mean delta) and %.2f %% (unchanged)", row->value, m, d,
                      row->errors[SW_EVAL_UNCHANGED].cycle_err_pct);
    }
    /* Extrapolated to 20 from 0-10: measured 4.87 vs 12.21 deg (legs), the same margin holds. */
    const sw_eval_row *x = &report.extrapolation.summary[0];
    ck_assert(x->errors[SW_EVAL_METHOD].rms_legs_deg <= 0.6 * x->errors[SW_EVAL_UNCHANGED].rms_legs_deg);
}
END_TEST

/* No regression on the generated set, whose heel strikes are known: the default alignment (time
 * normalisation, slope walks direct as their contacts are known) against the paper's. Against
 * the captured walks its leg error is no worse at any slope, extrapolated too, within 0.02
 * degrees (the 0.02 leaves room for one person's cycle-to-cycle noise moving a fold's alignment,
 * not for a systematic loss); in true phase it is lower than the paper's and within 1.1 times the
 * oracle's floor (measured 0.95-1.05 on the default set, docs/evaluation.md); the cycle errors
 * are the same (both fit the cycle line on the same representative cycles). */
START_TEST(no_regression_against_the_paper_alignment) {
    ck_assert(fixture_ok);
    ck_assert_int_eq(report.alignment, SW_ALIGN_LINEAR);
    ck_assert_int_eq(report.slope_walks, SW_FIT_SLOPE_WALKS_AUTO);
    ck_assert_int_eq(paper.alignment, SW_ALIGN_DTW);
    for (int k = 0; k < 2; k++) {
        const sw_eval_table *d = k ? &report.extrapolation : &report.interpolation;
        const sw_eval_table *p = k ? &paper.extrapolation : &paper.interpolation;
        ck_assert_int_eq(d->summary_count, p->summary_count);
        for (int i = 0; i < d->summary_count; i++) {
            const sw_eval_row *dr = &d->summary[i], *pr = &p->summary[i];
            const sw_eval_errors *a = &dr->errors[SW_EVAL_METHOD], *b = &pr->errors[SW_EVAL_METHOD];
            const sw_eval_errors *ap = &dr->phase[SW_EVAL_METHOD], *bp = &pr->phase[SW_EVAL_METHOD];
            printf("eval: at %g%s legs %.3f (paper alignment %.3f), in true phase %.3f (%.3f, floor %.3f), cycle %.3f "
                   "%% (%.3f %%)\n",
                   dr->value, k ? " extrapolated" : "", a->rms_legs_deg, b->rms_legs_deg, ap->rms_legs_deg,
                   bp->rms_legs_deg, dr->has_oracle ? dr->oracle.rms_legs_deg : 0.0, a->cycle_err_pct, b->cycle_err_pct);
            ck_assert_double_le(a->rms_legs_deg, b->rms_legs_deg + 0.02);
            ck_assert(dr->has_phase && pr->has_phase);
            ck_assert_double_lt(ap->rms_legs_deg, bp->rms_legs_deg);
            if (dr->has_oracle) ck_assert_double_le(ap->rms_legs_deg, 1.1 * dr->oracle.rms_legs_deg);
            ck_assert_double_eq_tol(a->cycle_err_pct, b->cycle_err_pct, 1e-9);
        }
    }
}
END_TEST

/* --variants: every variant in each table, in the variants' order (a tiny set: 3 people x 0,
 * 10 deg x 4 s with known heel strikes, no extrapolation, so that twelve evaluations stay quick):
 * against the captured walks, against the oracle floor in true phase, the shape; no truth walks,
 * so no table against them. */
START_TEST(variants_print_side_by_side) {
    ck_assert(fixture_ok);
    char tiny[96], args[512];
    snprintf(tiny, sizeof tiny, "%s/tiny", dir);
    static const double slopes[] = {0.0, 10.0};
    sw_gen_desc d = {0};
    d.people = 3;
    d.slope_count = 2;
    d.slopes_deg = slopes;
    d.duration_s = 4;
    d.write_contacts = 1;
    sw_error err;
    ck_assert_int_eq(sw_gen_write_set(&d, tiny, NULL, &err), SW_OK);
    snprintf(args, sizeof args, "eval --quiet --variants --no-extrapolation '%s/manifest.tsv'", tiny);
    ck_assert_msg(sw_test_run_cli(args, out, sizeof out) == 0, "printed: %s", out);
    const char *at = out;
    static const char *const titles[] = {"against the captured walks", "oracle floor", "Shape of the predicted"};
    for (int t = 0; t < 3; t++) {
        ck_assert_msg((at = strstr(at, titles[t])), "no table '%s' in order in %s", titles[t], out);
        const char *v = at;
        for (int k = 0; k < sw_eval_variant_count; k++)
            ck_assert_msg((v = strstr(v, sw_eval_variants[k].name)), "table %d lacks %s", t, sw_eval_variants[k].name);
    }
    ck_assert_ptr_null(strstr(out, "against the truth walks"));
    snprintf(args, sizeof args, "eval --quiet --variants --json '%s/manifest.tsv'", tiny);
    ck_assert_int_eq(sw_test_run_cli(args, out, sizeof out), 2);
}
END_TEST

/* The unchanged baseline is the level cycle itself, so its cycle error is the captured
 * slope walk's lengthening: 1.5 % per degree on average in the generator, with the real
 * spread between people (docs/generator.md); these four people lengthen by 2-13 % at 10. */
START_TEST(unchanged_cycle_error_is_the_lengthening) {
    ck_assert(fixture_ok);
    double at10 = report.interpolation.summary[0].errors[SW_EVAL_UNCHANGED].cycle_err_pct;
    double at20 = report.interpolation.summary[1].errors[SW_EVAL_UNCHANGED].cycle_err_pct;
    ck_assert_msg(at10 > 2 && at10 < 25 && at20 > at10, "%.2f %% at 10, %.2f %% at 20", at10, at20);
}
END_TEST

/* With every walk's heel strikes known the true-phase table is there for every row, and the
 * oracle is the floor it is meant to be: the same mean difference as the mean-delta baseline
 * without the alignment, so under the paper's alignment (DTW, the medoid cycle) never worse than
 * that baseline measured in true phase. Under the default (time normalisation between the known
 * heel strikes) the mean-delta baseline *is* that mean difference, taken on each clip's mean
 * cycle rather than its medoid: within 5 % of the oracle either way (the mean of a clip's cycles
 * can come under the medoid's floor by their noise). Both stay well under the unchanged walk. */
START_TEST(true_phase_table_and_oracle_floor) {
    ck_assert(fixture_ok);
    for (int i = 0; i < report.interpolation.row_count; i++)
        ck_assert(report.interpolation.rows[i].has_phase && report.interpolation.rows[i].has_oracle);
    for (int s = 0; s < report.interpolation.summary_count; s++) {
        const sw_eval_row *row = &report.interpolation.summary[s];
        ck_assert(row->has_phase && row->has_oracle);
        const sw_eval_errors *o = &row->oracle, *d = &row->phase[SW_EVAL_MEAN_DELTA], *u = &row->phase[SW_EVAL_UNCHANGED];
        printf("eval: true phase at %g: oracle %.2f / %.2f, mean delta %.2f / %.2f, method %.2f / %.2f, unchanged "
               "%.2f / %.2f (legs / sagittal)\n",
               row->value, o->rms_legs_deg, o->rms_sagittal_deg, d->rms_legs_deg, d->rms_sagittal_deg,
               row->phase[SW_EVAL_METHOD].rms_legs_deg, row->phase[SW_EVAL_METHOD].rms_sagittal_deg, u->rms_legs_deg,
               u->rms_sagittal_deg);
        const sw_eval_errors *pd = &paper.interpolation.summary[s].phase[SW_EVAL_MEAN_DELTA];
        ck_assert_double_le(o->rms_legs_deg, pd->rms_legs_deg);
        ck_assert_double_le(o->rms_sagittal_deg, pd->rms_sagittal_deg);
        ck_assert_double_eq_tol(d->rms_legs_deg, o->rms_legs_deg, 0.05 * o->rms_legs_deg);
        ck_assert_double_lt(d->rms_legs_deg, 0.6 * u->rms_legs_deg);
        /* the sagittal channels are the ones that change: their RMS is above the legs' */
        ck_assert_double_gt(u->rms_sagittal_deg, u->rms_legs_deg);
    }
    /* the extrapolated value is in no training walk: the true phase, but no oracle there */
    for (int i = 0; i < report.extrapolation.row_count; i++)
        ck_assert(report.extrapolation.rows[i].has_phase && !report.extrapolation.rows[i].has_oracle);
}
END_TEST

START_TEST(json_has_its_keys) {
    char args[512];
    snprintf(args, sizeof args, "eval --quiet --json '%s'", manifest);
    ck_assert_msg(sw_test_run_cli(args, out, sizeof out) == 0, "printed: %s", out);
    static const char *const keys[] = {"\"rows\": [", "\"summary\": [", "\"extrapolation\": {", "\"person\": \"p1\"",
                                       "\"slope\": 10", "\"method\": {", "\"unchanged\": {", "\"mean_delta\": {",
                                       "\"all_components\": {", "\"rms_all_deg\": ", "\"rms_legs_deg\": ",
                                       "\"cycle_err_pct\": ", "\"alignment\": \"linear\"",
                                       "\"slope_walks\": \"auto\"", "\"shape_against\": \"captured\"",
                                       "\"change\": [", "\"shape\": {\"", "\"amplitude\": ",
                                       "\"extrapolation_change\": ["};
    for (size_t k = 0; k < sizeof keys / sizeof keys[0]; k++) ck_assert_msg(strstr(out, keys[k]), "no %s in %s", keys[k], out);
    ck_assert_ptr_null(strstr(out, "nan"));
    int people = 0;
    for (const char *p = out; (p = strstr(p, "\"person\"")); p++) people++;
    ck_assert_int_eq(people, 8 + 4); /* the rows, then the extrapolation's rows */
    ck_assert_int_eq(out[0], '{');
}
END_TEST

START_TEST(holdout_evaluates_one_person) {
    ck_assert(fixture_ok);
    sw_eval_options o = {0};
    o.holdout = "p2";
    sw_eval_report one;
    sw_error err;
    ck_assert_int_eq(sw_eval_run(manifest, &o, &one, &err), SW_OK);
    ck_assert_int_eq(one.fold_count, 1);
    ck_assert_int_eq(one.interpolation.row_count, 2);
    /* the same fold as in the full run, so the same figures */
    int found = 0;
    for (int i = 0; i < report.interpolation.row_count; i++) {
        const sw_eval_row *row = &report.interpolation.rows[i];
        if (strcmp(row->person, "p2") != 0) continue;
        const sw_eval_row *same = &one.interpolation.rows[found++];
        ck_assert_str_eq(same->person, "p2");
        ck_assert_double_eq(same->value, row->value);
        ck_assert_double_eq_tol(same->errors[SW_EVAL_METHOD].rms_legs_deg, row->errors[SW_EVAL_METHOD].rms_legs_deg, 1e-12);
    }
    ck_assert_int_eq(found, 2);
    sw_eval_report_free(&one);

    char args[512];
    snprintf(args, sizeof args, "eval --quiet --no-extrapolation --holdout p3 '%s'", manifest);
    ck_assert_msg(sw_test_run_cli(args, out, sizeof out) == 0, "printed: %s", out);
    ck_assert_ptr_nonnull(strstr(out, "1 fold,"));
    ck_assert_ptr_nonnull(strstr(out, " p3 "));
    ck_assert_ptr_null(strstr(out, " p1 "));
    ck_assert_ptr_null(strstr(out, "Extrapolation"));
    snprintf(args, sizeof args, "eval --quiet --holdout nobody '%s'", manifest);
    ck_assert_int_eq(sw_test_run_cli(args, out, sizeof out), 1);
    ck_assert_msg(strstr(out, "no person 'nobody'"), "printed: %s", out);
}
END_TEST

static const struct {
    const char *args, *says;
} bad_args[] = {
    {"eval", "MANIFEST is required"},
    {"eval --bogus m.tsv", "unknown option '--bogus'"},
    {"eval m.tsv --holdout", "--holdout needs a value"},
    {"eval m.tsv --frames 3", "--frames"},
    {"eval m.tsv --min-corr 2", "--min-corr"},
    {"eval m.tsv --json --markdown", "exclude each other"},
    {"eval a.tsv b.tsv", "unexpected argument 'b.tsv'"},
    {"eval --derive-cmu onlyone", "--derive-cmu takes CMU_DIR OUTDIR"},
    {"eval m.tsv --alignment warp", "--alignment takes dtw, events, events-dtw or linear"},
    {"eval m.tsv --slope-walks sideways", "--slope-walks takes direct, own-level or auto"},
    {"eval m.tsv --truth", "--truth needs a value"},
    {"eval --stages onlyone", "--stages takes CMU_DIR WORK_DIR"},
};

START_TEST(bad_arguments_are_usage_errors) {
    ck_assert_int_eq(sw_test_run_cli(bad_args[_i].args, out, sizeof out), 2);
    ck_assert_msg(strstr(out, bad_args[_i].says), "'%s' printed: %s", bad_args[_i].args, out);
}
END_TEST

START_TEST(bad_input_is_a_failure) {
    ck_assert_int_eq(sw_test_run_cli("eval --quiet /nonexistent/manifest.tsv", out, sizeof out), 1);
    ck_assert_ptr_nonnull(strstr(out, "/nonexistent/manifest.tsv"));
    ck_assert_int_eq(sw_test_run_cli("eval --help", out, sizeof out), 0);
    ck_assert_ptr_nonnull(strstr(out, "--holdout PERSON"));
    ck_assert_ptr_null(strstr(out, "--derive-cmu")); /* the hidden entry point stays hidden */
    /* two people: leaving one out leaves one, which cannot be fitted */
    char two[128];
    snprintf(two, sizeof two, "%s/two.tsv", dir);
    FILE *f = fopen(two, "w");
    ck_assert_ptr_nonnull(f);
    fputs("subject\tslope_deg\tpath\np1\t0\tp1_0.bvh\np1\t10\tp1_10.bvh\np2\t0\tp2_0.bvh\np2\t10\tp2_10.bvh\n", f);
    fclose(f);
    sw_eval_report r;
    sw_error err;
    ck_assert_int_eq(sw_eval_run(two, NULL, &r, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_ptr_nonnull(strstr(err.message, "needs at least 3"));
    ck_assert_int_eq(r.fold_count, 0);
}
END_TEST

Suite *sw_eval_suite(void) {
    Suite *s = suite_create("eval");
    TCase *tc = tcase_create("eval");
    tcase_add_unchecked_fixture(tc, setup, teardown);
    tcase_set_timeout(tc, 300);
    tcase_add_test(tc, every_person_and_slope_is_evaluated);
    tcase_add_test(tc, method_beats_the_unchanged_walk_at_every_slope);
    tcase_add_test(tc, unchanged_cycle_error_is_the_lengthening);
    tcase_add_test(tc, no_regression_against_the_paper_alignment);
    tcase_add_test(tc, variants_print_side_by_side);
    tcase_add_test(tc, true_phase_table_and_oracle_floor);
    tcase_add_test(tc, json_has_its_keys);
    tcase_add_test(tc, holdout_evaluates_one_person);
    tcase_add_loop_test(tc, bad_arguments_are_usage_errors, 0, (int)(sizeof bad_args / sizeof bad_args[0]));
    tcase_add_test(tc, bad_input_is_a_failure);
    suite_add_tcase(s, tc);
    return s;
}
