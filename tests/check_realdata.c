/* On the real ramp-walking curves beside the project (../shared/data/camargo2021: Camargo et
 * al. 2021, pooled curves.csv and ten people's own people.json; the suite exits 77, skipped,
 * when they are absent): the readers on the real files, the generator's calibration is the
 * data's, the generator's people-averaged walks lie within the real between-person SD with
 * a comparable spread and the real stride trend, walks of real people are their curves, the
 * evaluation on real people against the curve-space floor, and
 * the default model's realism table. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/eval.h"
#include "gen/gen_calibration.h"
#include "individual_study.h"
#include "test_util.h"

Suite *sw_realdata_suite(void);

#define N 150 /* the data's phase points */
#define INCLINE 10.6

static sw_reference_curves g_ref;
static sw_gait_curves g_people;

static void setup(void) {
    const char *dir = sw_test_realdata_dir();
    char path[4096];
    sw_error err;
    snprintf(path, sizeof path, "%s/curves.csv", dir);
    if (sw_reference_curves_read_file(path, &g_ref, &err) != SW_OK) sw_error_print(&err, stderr);
    snprintf(path, sizeof path, "%s/people.json", dir);
    if (sw_gait_curves_read_file(path, &g_people, &err) != SW_OK) sw_error_print(&err, stderr);
}

static void teardown(void) {
    sw_reference_curves_free(&g_ref);
    sw_gait_curves_free(&g_people);
}

/* The files as their README describes them: 150 points, three conditions, ten people with
 * strides of about a second; the README's figures at heel strike (knee flexion 7.7 level,
 * 31.5 incline, 14.2 decline; hip 22.6, 45.7, 18.3) are the pooled curves' first points. */
START_TEST(real_files_read) {
    ck_assert_int_eq(g_ref.sample_count, N);
    for (int c = 0; c < 3; c++) ck_assert(g_ref.present[c]);
    ck_assert_double_eq_tol(g_ref.mean[SW_RAMP_LEVEL][SW_SAGITTAL_KNEE][0], 7.7, 0.05);
    ck_assert_double_eq_tol(g_ref.mean[SW_RAMP_INCLINE][SW_SAGITTAL_KNEE][0], 31.5, 0.05);
    ck_assert_double_eq_tol(g_ref.mean[SW_RAMP_DECLINE][SW_SAGITTAL_KNEE][0], 14.2, 0.05);
    ck_assert_double_eq_tol(g_ref.mean[SW_RAMP_LEVEL][SW_SAGITTAL_HIP][0], 22.6, 0.05);
    ck_assert_double_eq_tol(g_ref.mean[SW_RAMP_INCLINE][SW_SAGITTAL_HIP][0], 45.7, 0.05);
    ck_assert_double_eq_tol(g_ref.mean[SW_RAMP_DECLINE][SW_SAGITTAL_HIP][0], 18.3, 0.05);
    ck_assert_int_eq(g_people.person_count, 10);
    ck_assert_int_eq(g_people.sample_count, N);
    ck_assert_str_eq(g_people.people[0].person, "AB06");
    double level = 0;
    for (int p = 0; p < 10; p++) {
        level += g_people.people[p].stride_s[SW_RAMP_LEVEL] / 10;
        for (int c = 0; c < 3; c++) {
            ck_assert_double_gt(g_people.people[p].stride_s[c], 0.9);
            ck_assert_double_lt(g_people.people[p].stride_s[c], 1.4);
        }
    }
    ck_assert_double_eq_tol(level, 1.013, 0.001);
}
END_TEST

/* The generator's table (offline/gen/gen_calibration.c) is what the fit of its model to these
 * data gives: regenerated here, every number equal to 1e-12 (the table holds 17 digits). */
START_TEST(generator_calibration_is_the_datas) {
    sw__gen_calibration c;
    ck_assert_int_eq(sw__gen_calibrate(&g_ref, &g_people, INCLINE, -INCLINE, &c), SW_OK);
    const sw__gen_calibration *t = &sw__gen_calibration_default;
    const double *a = (const double *)&c.level, *b = (const double *)&t->level;
    size_t n = (size_t)((const char *)(&c.stride_down_sd + 1) - (const char *)&c.level) / sizeof(double);
    for (size_t i = 0; i < n; i++)
        ck_assert_msg(fabs(a[i] - b[i]) <= 1e-12 * fmax(1.0, fabs(a[i])), "number %zu: %.17g in the table, %.17g from the data",
                      i, b[i], a[i]);
    ck_assert_int_eq(t->people, 10);
    ck_assert_double_eq(t->incline_deg, INCLINE);
}
END_TEST

/* The right leg's sagittal curves of a generated walk between its true contacts, averaged over
 * its cycles and resampled at the data's phase points (k / 149). */
static void walk_curves(const sw_bvh *b, const sw_gen_contacts *c, double out[3][N]) {
    static const char *const joints[3] = {"RightUpLeg", "RightLeg", "RightFoot"};
    static const double sign[3] = {-1, 1, -1};
    memset(out, 0, 3 * N * sizeof(double));
    ck_assert_int_ge(c->count, 3);
    for (int j = 0; j < 3; j++) {
        int ch = b->skeleton.joints[sw_skeleton_find_joint(&b->skeleton, joints[j])].first_channel + 1; /* X */
        for (int i = 0; i + 1 < c->count; i++)
            for (int k = 0; k < N; k++) {
                double x = c->frames[i] + (double)k * (c->frames[i + 1] - c->frames[i]) / (N - 1);
                int f = (int)floor(x);
                if (f >= b->frame_count - 1) f = b->frame_count - 2;
                double u = x - f, v0 = b->values[(size_t)f * 66 + (size_t)ch], v1 = b->values[(size_t)(f + 1) * 66 + (size_t)ch];
                out[j][k] += sign[j] * (v0 + u * (v1 - v0)) / (c->count - 1);
            }
    }
}

/* People-averaged curves and the mean (over the stride) of the between-person SD, of `people`
 * generated people at one slope. */
static void generated(const sw_gen_desc *d, int people, double slope, double mean[3][N], double sd[3]) {
    double (*all)[3][N] = malloc((size_t)people * sizeof *all);
    ck_assert_ptr_nonnull(all);
    for (int p = 0; p < people; p++) {
        sw_bvh b;
        sw_gen_contacts c;
        ck_assert_int_eq(sw_gen_walk(d, p, slope, &b, &c), SW_OK);
        walk_curves(&b, &c, all[p]);
        sw_gen_contacts_free(&c);
        sw_bvh_free(&b);
    }
    for (int j = 0; j < 3; j++) {
        sd[j] = 0;
        for (int k = 0; k < N; k++) {
            double m = 0, v = 0;
            for (int p = 0; p < people; p++) m += all[p][j][k] / people;
            for (int p = 0; p < people; p++) v += (all[p][j][k] - m) * (all[p][j][k] - m) / (people - 1);
            mean[j][k] = m;
            sd[j] += sqrt(v) / N;
        }
    }
    free(all);
}

/*
 * The generator's people-averaged hip, knee and ankle curves at +10.6 and
 * -10.6 deg lie within the real between-person SD of the real incline and decline mean curves
 * over at least 90 % of the stride, and level within the level SD, for the default set (six
 * people, seed 1) and another seed (measured: 100 % everywhere; the set's people come in
 * mirrored pairs, so its average is the model's, whose 6 harmonics and contact rounding stay
 * within about 1 deg of the real mean, well inside SDs of 2-10 deg).
 */
START_TEST(generator_within_the_real_sd) {
    static const double slopes[3] = {0.0, INCLINE, -INCLINE};
    static const uint64_t seeds[2] = {1, 20250};
    for (int s = 0; s < 2; s++) {
        sw_gen_desc d = {0};
        d.seed = seeds[s];
        d.duration_s = 8;
        for (int c = 0; c < 3; c++) {
            double mean[3][N], sd[3];
            generated(&d, 6, slopes[c], mean, sd);
            for (int j = 0; j < 3; j++) {
                int in = 0;
                for (int k = 0; k < N; k++) in += fabs(mean[j][k] - g_ref.mean[c][j][k]) <= g_ref.sd[c][j][k];
                printf("realdata: seed %llu %s %s: within the real SD over %.0f %% of the stride\n",
                       (unsigned long long)seeds[s], sw_ramp_condition_name(c), sw_sagittal_joint_name(j),
                       100.0 * in / N);
                ck_assert_msg(in >= 0.9 * N, "seed %llu %s %s: %d of %d points", (unsigned long long)seeds[s],
                              sw_ramp_condition_name(c), sw_sagittal_joint_name(j), in, N);
            }
        }
    }
}
END_TEST

/*
 * The spread between the generator's people is comparable with the real one: over 40 people
 * (seed 3), the between-person SD averaged over the stride lies within 0.6-1.4 times the real
 * SD averaged likewise, for every joint and condition (measured 0.72-1.1: offsets and
 * scalings of each curve carry 55-82 % of the real variance between people, clipped at two
 * SDs). And the stride: its mean lengthening from level is the ten people's (16.1 % up,
 * 9.2 % down) to within two standard errors of 40 draws of the real spread (11 % and 9 %
 * between people: 3.5 and 2.8 points).
 */
START_TEST(generator_spread_and_stride_are_real) {
    static const double slopes[3] = {0.0, INCLINE, -INCLINE};
    sw_gen_desc d = {0};
    d.seed = 3;
    d.people = 40;
    d.duration_s = 6;
    for (int c = 0; c < 3; c++) {
        double mean[3][N], sd[3];
        generated(&d, 40, slopes[c], mean, sd);
        for (int j = 0; j < 3; j++) {
            double real = 0;
            for (int k = 0; k < N; k++) real += g_ref.sd[c][j][k] / N;
            printf("realdata: %s %s: between-person SD %.2f deg, real %.2f (%.2fx)\n", sw_ramp_condition_name(c),
                   sw_sagittal_joint_name(j), sd[j], real, sd[j] / real);
            ck_assert_double_ge(sd[j], 0.6 * real);
            ck_assert_double_le(sd[j], 1.4 * real);
        }
    }
    double ratio[2] = {0, 0}, want[2] = {0, 0};
    for (int p = 0; p < 40; p++) {
        double t[3];
        for (int c = 0; c < 3; c++) {
            sw_bvh b;
            sw_gen_contacts ct;
            ck_assert_int_eq(sw_gen_walk(&d, p, slopes[c], &b, &ct), SW_OK);
            t[c] = (ct.frames[ct.count - 1] - ct.frames[0]) / 120.0 / (ct.count - 1);
            sw_gen_contacts_free(&ct);
            sw_bvh_free(&b);
        }
        ratio[0] += (t[1] / t[0] - 1) / 40;
        ratio[1] += (t[2] / t[0] - 1) / 40;
    }
    for (int q = 0; q < 10; q++) {
        const double *s = g_people.people[q].stride_s;
        want[0] += (s[SW_RAMP_INCLINE] / s[SW_RAMP_LEVEL] - 1) / 10;
        want[1] += (s[SW_RAMP_DECLINE] / s[SW_RAMP_LEVEL] - 1) / 10;
    }
    printf("realdata: stride lengthening at +-10.6 deg: generated %.1f %% / %.1f %%, real %.1f %% / %.1f %%\n",
           100 * ratio[0], 100 * ratio[1], 100 * want[0], 100 * want[1]);
    ck_assert_double_lt(fabs(ratio[0] - want[0]), 0.035);
    ck_assert_double_lt(fabs(ratio[1] - want[1]), 0.028);
}
END_TEST

/* A real person's walk is their curves: the right leg's channels between the walk's contacts
 * against the person's own curves, each gap spread linearly over the stride
 * (sw__periodic_from_closed's rule), within 0.1 deg (the builder's cubic through 150 samples
 * against this test's linear reading) plus what the contacts' rounding to whole frames moves
 * (half a frame times the curve's own rate of change there); the contacts are the person's
 * stride apart. */
START_TEST(real_walks_are_their_curves) {
    sw_curves_walk_desc d = {0};
    d.duration_s = 5;
    for (int p = 0; p < 10; p += 3)
        for (int c = 0; c < 3; c++) {
            sw_bvh b;
            sw_gen_contacts ct;
            ck_assert_int_eq(sw_gen_curves_walk(&g_people, p, (sw_ramp_condition)c, &d, &b, &ct), SW_OK);
            double stride = g_people.people[p].stride_s[c];
            for (int i = 0; i + 1 < ct.count; i++)
                ck_assert_int_le(abs(ct.frames[i + 1] - ct.frames[i] - (int)lround(stride * 120)), 1);
            double got[3][N];
            walk_curves(&b, &ct, got);
            double worst = 0, frames = stride * 120.0;
            for (int j = 0; j < 3; j++) {
                const double *x = g_people.people[p].deg[c][j];
                double gap = x[N - 1] - x[0];
                for (int k = 1; k < N - 1; k++) {
                    double rate = fabs(x[k + 1] - x[k - 1]) / 2 * (N - 1) / frames; /* deg a frame */
                    double e = fabs(got[j][k] - (x[k] - gap * k / (N - 1))) - 0.5 * rate;
                    worst = fmax(worst, e);
                }
            }
            ck_assert_msg(worst < 0.1, "%s %s: %.3f deg off its curves", g_people.people[p].person,
                          sw_ramp_condition_name(c), worst);
            sw_gen_contacts_free(&ct);
            sw_bvh_free(&b);
        }
}
END_TEST

/* The floor computed from the curves alone, without walks: for each person, their level
 * curves plus the other nine's mean (slope - level), against their slope curves; RMS over the
 * three joints and the stride; the mean over the people. And the same for the stride: their
 * level stride times the others' mean ratio. */
static void curve_floor(sw_ramp_condition c, double *out_rms, double *out_cycle_pct) {
    double rms = 0, cyc = 0;
    for (int p = 0; p < 10; p++) {
        double s = 0, ratio = 0;
        for (int q = 0; q < 10; q++)
            if (q != p) ratio += g_people.people[q].stride_s[c] / g_people.people[q].stride_s[SW_RAMP_LEVEL] / 9;
        for (int j = 0; j < 3; j++)
            for (int k = 0; k < N; k++) {
                double delta = 0;
                for (int q = 0; q < 10; q++)
                    if (q != p) delta += (g_people.people[q].deg[c][j][k] - g_people.people[q].deg[SW_RAMP_LEVEL][j][k]) / 9;
                double e = g_people.people[p].deg[SW_RAMP_LEVEL][j][k] + delta - g_people.people[p].deg[c][j][k];
                s += e * e;
            }
        rms += sqrt(s / (3 * N)) / 10;
        const double *t = g_people.people[p].stride_s;
        cyc += 100.0 * fabs(t[SW_RAMP_LEVEL] * ratio - t[c]) / t[c] / 10;
    }
    *out_rms = rms;
    *out_cycle_pct = cyc;
}

static const sw_eval_row *summary_at(const sw_eval_report *r, double value) {
    for (int i = 0; i < r->interpolation.summary_count; i++)
        if (r->interpolation.summary[i].value == value) return &r->interpolation.summary[i];
    ck_abort_msg("no summary at %g", value);
    return NULL;
}

/*
 * Through the normal eval on the ten real people's walks: the oracle of its
 * true-phase table is the floor computed from the curves alone (within 0.25 deg: eval resamples
 * to 40 frames and spreads each curve's gap, and the cycles' ends lie on whole frames, up to
 * half a frame (0.4 % of the stride) from the heel strikes, which at the knee's 400 deg/s moves
 * a point by up to 1.7 deg; measured 0.02-0.12 deg of RMS; within 0.5 points of cycle error
 * for the same reason); the method removes most of the slope's effect (under
 * 0.65 of the unchanged walk's error in true phase); and with the default alignment (time
 * normalisation between the heel strikes, the slope walks direct as their heel strikes are
 * known; docs/alignment.md) the method lies within 1.1 times the floor over the legs (measured
 * 1.00 up, 1.01 down), as it does with the paper's DTW kept linear (band 0.001, slope walks
 * direct: measured 1.01 and 1.05), against 1.5-1.6 times with the paper's DTW at its band 0.2:
 * what stood between the paper's alignment and the floor was the alignment, not the rest of the
 * pipeline.
 */
START_TEST(real_people_evaluated_against_the_floor) {
    char dir[256], set[300], m[400];
    ck_assert_ptr_nonnull(sw_test_temp_dir(dir, sizeof dir));
    snprintf(set, sizeof set, "%s/real", dir);
    sw_curves_walk_desc d = {0};
    d.duration_s = 5;
    d.write_contacts = 1;
    sw_error err;
    ck_assert_int_eq(sw_gen_write_curves_set(&g_people, &d, "people.json", set, NULL, &err), SW_OK);
    snprintf(m, sizeof m, "%s/manifest.tsv", set);
    for (int pass = 0; pass < 2; pass++) {
        sw_eval_options o = {0};
        o.no_extrapolation = 1;
        if (pass) {
            o.fit.alignment = SW_FIT_ALIGNMENT_DTW;
            o.fit.slope_walks = SW_FIT_SLOPE_WALKS_DIRECT;
            o.fit.dtw_band = 0.001;
        }
        sw_eval_report r;
        ck_assert_msg(sw_eval_run(m, &o, &r, &err) == SW_OK, "%s", err.message);
        ck_assert_int_eq(r.fold_count, 10);
        for (int side = 0; side < 2; side++) {
            double v = side ? -INCLINE : INCLINE;
            const sw_eval_row *row = summary_at(&r, v);
            ck_assert(row->has_phase && row->has_oracle);
            double floor_rms, floor_cyc;
            curve_floor(side ? SW_RAMP_DECLINE : SW_RAMP_INCLINE, &floor_rms, &floor_cyc);
            const sw_eval_errors *me = &row->phase[SW_EVAL_METHOD], *un = &row->phase[SW_EVAL_UNCHANGED];
            printf("realdata: %s at %+g: floor from the curves %.2f deg %.1f %%, oracle %.2f deg %.1f %%; method "
                   "%.2f / %.2f (legs / sagittal, %.2fx / %.2fx), unchanged %.2f / %.2f\n",
                   pass ? "DTW band 0.001" : "default", v, floor_rms, floor_cyc, row->oracle.rms_sagittal_deg,
                   row->oracle.cycle_err_pct, me->rms_legs_deg, me->rms_sagittal_deg,
                   me->rms_legs_deg / row->oracle.rms_legs_deg, me->rms_sagittal_deg / row->oracle.rms_sagittal_deg,
                   un->rms_legs_deg, un->rms_sagittal_deg);
            ck_assert_double_lt(fabs(row->oracle.rms_sagittal_deg - floor_rms), 0.25);
            ck_assert_double_lt(fabs(row->oracle.cycle_err_pct - floor_cyc), 0.5);
            ck_assert_double_lt(me->rms_legs_deg, 0.65 * un->rms_legs_deg);
            ck_assert_double_lt(me->rms_sagittal_deg, 0.65 * un->rms_sagittal_deg);
            ck_assert_double_le(me->rms_legs_deg, 1.1 * row->oracle.rms_legs_deg);
        }
        sw_eval_report_free(&r);
    }
    ck_assert_int_eq(sw_test_remove_dir(dir), 0);
}
END_TEST

/*
 * The default model (the generator's default set, 8-second walks here, the
 * default fit) against the real curves: the goals, 75 % of the stride within the real SD in
 * every condition and a change from level within 4.5 deg RMS up and down, with the change
 * following the real one in shape (correlation over 0.9). Measured on the 20-second default set
 * (docs/evaluation.md, "Against real ramp walking"): 1.00 of the stride everywhere, changes of
 * 0.3-0.7 deg RMS, r = 1.00; the paper's alignment had 0.41-0.84 and up to 10.3 deg, its DTW
 * moving the swing's timing. The figures are printed.
 */
START_TEST(default_model_realism) {
    char dir[256], set[300], m[400];
    ck_assert_ptr_nonnull(sw_test_temp_dir(dir, sizeof dir));
    snprintf(set, sizeof set, "%s/default", dir);
    sw_gen_desc d = {0};
    d.duration_s = 8;
    d.write_contacts = 1;
    sw_error err;
    ck_assert_int_eq(sw_gen_write_set(&d, set, NULL, &err), SW_OK);
    snprintf(m, sizeof m, "%s/manifest.tsv", set);
    sw_model *model = sw_test_fit_manifest(m);
    sw_realism real;
    ck_assert_msg(sw_realism_run(model, m, &g_ref, NULL, &real, &err) == SW_OK, "%s", err.message);
    sw_realism_print_text(&real, stdout);
    for (int j = 0; j < 3; j++) {
        ck_assert_double_ge(real.figures[SW_RAMP_LEVEL][j].share_within_sd, 0.9);
        for (int c = 1; c < 3; c++) {
            ck_assert_double_ge(real.figures[c][j].share_within_sd, 0.75);
            ck_assert_double_le(real.figures[c][j].change_rms_deg, 4.5);
            ck_assert_double_gt(real.figures[c][j].change_corr, 0.9);
        }
    }
    sw_realism_free(&real);
    sw_model_destroy(model);
    ck_assert_int_eq(sw_test_remove_dir(dir), 0);
}
END_TEST

/*
 * Individual differences: four ways of predicting a person's own response
 * from their level walk, leave one of the ten out, in curve space (individual_study.c). Its
 * floor is curve_floor's (the same mean difference, to 1e-9), and none reaches the goal of
 * 0.9 times that floor up or down: the best is 0.98 (incline, regression on the level walk's
 * first component), most lie at 1.00-1.05; a line of the stride's lengthening on the level
 * stride does worse than the mean ratio. With ten people, what is individual in a response is
 * not visible in the level walk by these measures (docs/evaluation.md).
 */
START_TEST(individual_differences_stay_at_the_floor) {
    sw_study_result r;
    ck_assert(sw_study_run(&g_people, &r));
    for (int side = 0; side < 2; side++) {
        double floor_rms, floor_cyc;
        curve_floor(side ? SW_RAMP_DECLINE : SW_RAMP_INCLINE, &floor_rms, &floor_cyc);
        ck_assert_double_eq_tol(r.rms[side][SW_STUDY_FLOOR], floor_rms, 1e-9);
        ck_assert_double_eq_tol(r.cycle_floor_pct[side], floor_cyc, 1e-9);
        for (int k = 1; k < SW_STUDY_PREDICTOR_COUNT; k++) {
            double ratio = r.rms[side][k] / r.rms[side][SW_STUDY_FLOOR];
            printf("realdata: %s, %s: %.2f x the floor\n", side ? "decline" : "incline", sw_study_predictor_name(k), ratio);
            ck_assert_double_gt(ratio, 0.95);
            ck_assert_double_lt(ratio, 1.10);
        }
        ck_assert_double_gt(r.cycle_line_pct[side], r.cycle_floor_pct[side]);
    }
}
END_TEST

Suite *sw_realdata_suite(void) {
    Suite *s = suite_create("realdata");
    TCase *tc = tcase_create("camargo2021");
    tcase_add_unchecked_fixture(tc, setup, teardown);
    tcase_set_timeout(tc, 600);
    tcase_add_test(tc, real_files_read);
    tcase_add_test(tc, generator_calibration_is_the_datas);
    tcase_add_test(tc, generator_within_the_real_sd);
    tcase_add_test(tc, generator_spread_and_stride_are_real);
    tcase_add_test(tc, real_walks_are_their_curves);
    tcase_add_test(tc, real_people_evaluated_against_the_floor);
    tcase_add_test(tc, individual_differences_stay_at_the_floor);
    tcase_add_test(tc, default_model_realism);
    suite_add_tcase(s, tc);
    return s;
}
