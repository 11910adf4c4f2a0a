/* Measured gait curves without the real data: the JSON reader, the per-person and pooled
 * readers on good and bad input (fixtures in tests/data/curves, made-up curves), walks from
 * curves (their channels are the curves, at the person's stride), the set writer and the CLI,
 * and the realism table's arithmetic on a reference it must match. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/json_read.h"
#include "test_util.h"

Suite *sw_curves_suite(void);

#define PI 3.14159265358979323846

static char g_out[1 << 16];

static const char *fixture(const char *name, char *buf, size_t size) {
    snprintf(buf, size, "%s/curves/%s", SW_TEST_DATA_DIR, name);
    return buf;
}

/* ---- the JSON reader ------------------------------------------------------------------- */

START_TEST(json_values_and_positions) {
    static const char text[] = "{\"a\": [1, -2.5e1, true, null],\n \"s\": \"x\\u00e9\\n\\ud83d\\ude00\", \"n\": NaN}";
    sw__json v;
    sw_error err;
    ck_assert_int_eq(sw__json_parse(text, sizeof text - 1, "t", &v, &err), SW_OK);
    ck_assert_int_eq(v.type, SW__JSON_OBJECT);
    ck_assert_int_eq(v.count, 3);
    const sw__json *a = sw__json_member(&v, "a"), *s = sw__json_member(&v, "s"), *n = sw__json_member(&v, "n");
    ck_assert_ptr_nonnull(a);
    ck_assert_int_eq(a->count, 4);
    ck_assert_double_eq(a->items[1].number, -25.0);
    ck_assert_int_eq(a->items[2].type, SW__JSON_TRUE);
    ck_assert_int_eq(a->items[3].type, SW__JSON_NULL);
    ck_assert_str_eq(s->string, "x\xc3\xa9\n\xf0\x9f\x98\x80");
    ck_assert_int_eq(s->line, 2);
    ck_assert_int_eq(s->column, 7);
    ck_assert(isnan(n->number));
    ck_assert_ptr_null(sw__json_member(&v, "b"));
    sw__json_free(&v);
}
END_TEST

static const struct {
    const char *text;
    sw_result result;
    int line, column;
} bad_json[] = {
    {"", SW_ERROR_EMPTY_INPUT, 0, 0},
    {"  \n ", SW_ERROR_EMPTY_INPUT, 0, 0},
    {"[1,]", SW_ERROR_SYNTAX, 1, 4},
    {"[1 2]", SW_ERROR_SYNTAX, 1, 4},
    {"{\"a\" 1}", SW_ERROR_SYNTAX, 1, 6},
    {"{\"a\": 1, \"a\": 2}", SW_ERROR_SYNTAX, 1, 10},
    {"[01]", SW_ERROR_SYNTAX, 1, 3},
    {"[1.]", SW_ERROR_SYNTAX, 1, 4},
    {"[\"a\nb\"]", SW_ERROR_SYNTAX, 1, 4},
    {"[\"\\x\"]", SW_ERROR_SYNTAX, 1, 3},
    {"[\"\\ud800\"]", SW_ERROR_SYNTAX, 1, 3},
    {"[\"\\u0000\"]", SW_ERROR_SYNTAX, 1, 3},
    {"[1]\n x", SW_ERROR_SYNTAX, 2, 2},
    {"[1, \"abc", SW_ERROR_SYNTAX, 1, 5},
    {"{\"a\": [1, 2", SW_ERROR_SYNTAX, 1, 12},
    {"[tru]", SW_ERROR_SYNTAX, 1, 2},
};

START_TEST(json_errors_name_line_and_column) {
    sw__json v;
    sw_error err;
    const char *t = bad_json[_i].text;
    ck_assert_int_eq(sw__json_parse(t, strlen(t), "bad.json", &v, &err), bad_json[_i].result);
    ck_assert_int_eq(err.result, bad_json[_i].result);
    ck_assert_str_eq(err.file, "bad.json");
    ck_assert_msg(err.line == bad_json[_i].line && err.column == bad_json[_i].column, "'%s': %d:%d %s", t, err.line,
                  err.column, err.message);
    ck_assert_int_eq(v.type, SW__JSON_NULL); /* zeroed */
}
END_TEST

START_TEST(json_nul_byte_and_depth) {
    sw__json v;
    sw_error err;
    ck_assert_int_eq(sw__json_parse("[1,\0 2]", 7, "nul", &v, &err), SW_ERROR_BINARY_DATA);
    char deep[200];
    memset(deep, '[', 100);
    memset(deep + 100, ']', 100);
    ck_assert_int_eq(sw__json_parse(deep, 200, "deep", &v, &err), SW_ERROR_LIMIT_EXCEEDED);
    ck_assert_int_eq(sw__json_parse(deep + 36, 128, "ok", &v, &err), SW_OK); /* 64 levels */
    sw__json_free(&v);
}
END_TEST

/* ---- per-person curves ------------------------------------------------------------------- */

START_TEST(people_fixture_reads_back) {
    char path[512];
    sw_gait_curves c;
    sw_error err;
    ck_assert_msg(sw_gait_curves_read_file(fixture("two_people.json", path, sizeof path), &c, &err) == SW_OK, "%s",
                  err.message);
    ck_assert_int_eq(c.person_count, 2);
    ck_assert_int_eq(c.sample_count, 16);
    ck_assert_str_eq(c.people[0].person, "P1");
    ck_assert_str_eq(c.people[1].person, "P-2");
    ck_assert_double_eq(c.people[0].stride_s[SW_RAMP_INCLINE], 1.1);
    ck_assert_double_eq(c.people[1].stride_s[SW_RAMP_DECLINE], 1.1);
    /* the fixture's hip: 10 + 18 cos(2 pi t) + 8 (incline) + 2 (P-2), t = k / 15 */
    ck_assert_double_eq_tol(c.people[1].deg[SW_RAMP_INCLINE][SW_SAGITTAL_HIP][0], 38.0, 1e-9);
    ck_assert_double_eq_tol(c.people[1].deg[SW_RAMP_INCLINE][SW_SAGITTAL_HIP][15], 38.0, 1e-9);
    ck_assert_str_eq(sw_ramp_condition_name(SW_RAMP_DECLINE), "decline");
    ck_assert_str_eq(sw_sagittal_joint_name(SW_SAGITTAL_ANKLE), "ankle");
    sw_gait_curves_free(&c);
    sw_gait_curves_free(&c); /* freeing twice is fine */
}
END_TEST

/* Every bad file: its code, the file and line, and a message naming the person and field. */
static const struct {
    const char *file;
    sw_result result;
    const char *says;
} bad_people[] = {
    {"missing_condition.json", SW_ERROR_SYNTAX, "P1: no 'decline' record"},
    {"wrong_length.json", SW_ERROR_FRAME_MISMATCH, "P1 incline: 'knee_flexion_deg' has 15 values, the first curve 16"},
    {"non_finite.json", SW_ERROR_NON_FINITE, "P1 level: 'ankle_dorsiflexion_deg' value 3 is not finite"},
    {"overflow.json", SW_ERROR_NON_FINITE, "P-2 incline: 'hip_flexion_deg' value 0 is not finite"},
    {"zero_stride.json", SW_ERROR_BAD_NUMBER, "P-2 level: 'stride_s' 0 is not a stride duration"},
    {"no_stride.json", SW_ERROR_SYNTAX, "P-2 decline: 'stride_s' is missing"},
    {"duplicate.json", SW_ERROR_DUPLICATE_NAME, "P1 incline: a second record (the first is on line"},
    {"bad_person.json", SW_ERROR_SYNTAX, "the person '../P1' must be"},
    {"unknown_condition.json", SW_ERROR_SYNTAX, "P-2: the condition 'uphill' is not level, incline or decline"},
    {"string_value.json", SW_ERROR_SYNTAX, "P1 decline: 'knee_flexion_deg' value 5 is a string, not a number"},
    {"too_short.json", SW_ERROR_FRAME_MISMATCH, "P1 level: 'hip_flexion_deg' has fewer than 16 values"},
    {"not_an_array.json", SW_ERROR_SYNTAX, "expected an array of records"},
    {"truncated.json", SW_ERROR_SYNTAX, "the text ends inside an object"},
};

START_TEST(bad_people_files_name_person_and_field) {
    char path[512];
    sw_gait_curves c;
    sw_error err;
    fixture(bad_people[_i].file, path, sizeof path);
    ck_assert_int_eq(sw_gait_curves_read_file(path, &c, &err), bad_people[_i].result);
    ck_assert_int_eq(err.result, bad_people[_i].result);
    ck_assert_str_eq(err.file, path);
    ck_assert_int_gt(err.line, 0);
    ck_assert_msg(strstr(err.message, bad_people[_i].says), "%s: '%s'", bad_people[_i].file, err.message);
    ck_assert_int_eq(c.person_count, 0);
    ck_assert_ptr_null(c.people);
    ck_assert_ptr_null(c.values);
    /* the tool says the same, with the file and line, and exits 1 */
    char args[1024];
    snprintf(args, sizeof args, "gen --quiet --from-curves '%s' -o /nonexistent/never", path);
    ck_assert_int_eq(sw_test_run_cli(args, g_out, sizeof g_out), 1);
    ck_assert_msg(strstr(g_out, bad_people[_i].says), "%s", g_out);
}
END_TEST

START_TEST(people_from_memory_and_missing_file) {
    sw_gait_curves c;
    sw_error err;
    ck_assert_int_eq(sw_gait_curves_read_memory("[]", 2, "empty", &c, &err), SW_ERROR_EMPTY_INPUT);
    ck_assert_int_eq(sw_gait_curves_read_file("/nonexistent/people.json", &c, &err), SW_ERROR_IO);
    ck_assert_int_eq(sw_gait_curves_read_memory(NULL, 0, NULL, NULL, &err), SW_ERROR_INVALID_ARGUMENT);
}
END_TEST

/* ---- pooled reference curves -------------------------------------------------------------- */

/* Writes a pooled CSV of n points per condition from the fixture's made-up shapes, optionally
 * broken by `edit` (applied to the row text before writing). Columns in another order than
 * curves.csv's, and an extra one, which the reader ignores. */
static void write_reference(const char *path, int n, int conditions, int break_kind) {
    FILE *f = fopen(path, "w");
    ck_assert_ptr_nonnull(f);
    fprintf(f, "phase_pct,condition,knee_flexion_mean_deg,knee_flexion_sd_deg,hip_flexion_mean_deg,hip_flexion_sd_deg,"
               "ankle_dorsiflexion_mean_deg,ankle_dorsiflexion_sd_deg,note\n");
    static const char *const names[3] = {"level", "incline", "decline"};
    for (int c = 0; c < conditions; c++)
        for (int k = 0; k < n; k++) {
            double t = (double)k / (n - 1), phase = 100.0 * t;
            if (break_kind == 1 && c == 1 && k == 3) phase += 5.0; /* out of order */
            double sd = break_kind == 2 && k == 2 ? -1.0 : 4.0;
            fprintf(f, "%.4f,%s,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,x\n", phase, names[c], 30 - 25 * cos(2 * PI * (t - 0.72)),
                    sd, 10 + 18 * cos(2 * PI * t) + c, 4.0, -3 + 8 * sin(2 * PI * (t - 0.3)), 3.0);
        }
    if (break_kind == 3) fprintf(f, "0.0000,level,1,1,1\n");
    fclose(f);
}

START_TEST(reference_reads_and_refuses) {
    char dir[256], path[512];
    ck_assert_ptr_nonnull(sw_test_temp_dir(dir, sizeof dir));
    snprintf(path, sizeof path, "%s/ref.csv", dir);
    sw_reference_curves r;
    sw_error err;
    write_reference(path, 20, 3, 0);
    ck_assert_msg(sw_reference_curves_read_file(path, &r, &err) == SW_OK, "%s", err.message);
    ck_assert_int_eq(r.sample_count, 20);
    for (int c = 0; c < 3; c++) ck_assert(r.present[c]);
    ck_assert_double_eq_tol(r.mean[SW_RAMP_INCLINE][SW_SAGITTAL_HIP][0], 29.0, 1e-9);
    ck_assert_double_eq_tol(r.sd[SW_RAMP_LEVEL][SW_SAGITTAL_ANKLE][7], 3.0, 1e-12);
    sw_reference_curves_free(&r);
    write_reference(path, 20, 1, 0); /* level alone is enough */
    ck_assert_int_eq(sw_reference_curves_read_file(path, &r, &err), SW_OK);
    ck_assert(r.present[SW_RAMP_LEVEL] && !r.present[SW_RAMP_INCLINE] && !r.mean[SW_RAMP_INCLINE][0]);
    sw_reference_curves_free(&r);
    static const struct {
        int n, conditions, kind;
        sw_result result;
        const char *says;
    } bad[] = {
        {20, 3, 1, SW_ERROR_SYNTAX, "the incline rows must run 0"},
        {20, 3, 2, SW_ERROR_BAD_NUMBER, "knee_flexion_sd_deg -1 is negative"},
        {20, 3, 3, SW_ERROR_SYNTAX, "5 columns, the header has 9"},
        {10, 3, 0, SW_ERROR_FRAME_MISMATCH, "fewer than 16"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        write_reference(path, bad[i].n, bad[i].conditions, bad[i].kind);
        ck_assert_int_eq(sw_reference_curves_read_file(path, &r, &err), bad[i].result);
        ck_assert_msg(strstr(err.message, bad[i].says), "%zu: %s", i, err.message);
        ck_assert_ptr_null(r.values);
    }
    FILE *f = fopen(path, "w");
    fprintf(f, "condition,phase_pct\nlevel,0\n");
    fclose(f);
    ck_assert_int_eq(sw_reference_curves_read_file(path, &r, &err), SW_ERROR_SYNTAX);
    ck_assert_msg(strstr(err.message, "no column 'hip_flexion_mean_deg'"), "%s", err.message);
    ck_assert_int_eq(sw_test_remove_dir(dir), 0);
}
END_TEST

/* ---- walks from curves ------------------------------------------------------------------ */

/* The value of the fixture's periodic curve (gap spread linearly, docs/generator.md) at phase
 * p, by linear interpolation: the test's own reading, next to the walk builder's cubic. */
static double curve_at(const double *x, int n, double p) {
    double gap = x[n - 1] - x[0], t = (p - floor(p)) * (n - 1);
    int k = (int)floor(t);
    double u = t - k;
    double a = x[k] - gap * k / (n - 1), b = k + 1 < n - 1 ? x[k + 1] - gap * (k + 1) / (n - 1) : x[0];
    return a + u * (b - a);
}

/* The walk's channels are the person's curves: right hip X = -hip flexion, knee X = knee
 * flexion, foot X = -dorsiflexion at the right leg's phase (heel strikes from the contacts),
 * the left leg the same half a stride later; the contacts are one stride apart. Tolerance:
 * the builder interpolates the 16 samples with a cubic, this test linearly; the fixture's
 * curves change by at most about 10 deg between samples, so the two readings differ by at
 * most a degree or so (a quarter of the second difference); 1.5 deg is the bound. */
START_TEST(walk_channels_are_the_curves) {
    char path[512];
    sw_gait_curves c;
    sw_error err;
    ck_assert_int_eq(sw_gait_curves_read_file(fixture("two_people.json", path, sizeof path), &c, &err), SW_OK);
    sw_curves_walk_desc d = {0};
    d.duration_s = 4;
    for (int cond = 0; cond < SW_RAMP_CONDITION_COUNT; cond++) {
        sw_bvh b;
        sw_gen_contacts ct;
        ck_assert_int_eq(sw_gen_curves_walk(&c, 1, (sw_ramp_condition)cond, &d, &b, &ct), SW_OK);
        ck_assert_int_eq(b.frame_count, 480);
        ck_assert_int_eq(b.skeleton.channel_count, 66);
        double stride = c.people[1].stride_s[cond];
        ck_assert_int_ge(ct.count, 3);
        for (int i = 0; i + 1 < ct.count; i++) ck_assert_int_le(abs(ct.frames[i + 1] - ct.frames[i] - (int)lround(stride * 120)), 1);
        const char *joints[2][3] = {{"LeftUpLeg", "LeftLeg", "LeftFoot"}, {"RightUpLeg", "RightLeg", "RightFoot"}};
        const double sign[3] = {-1, 1, -1};
        double worst = 0;
        for (int f = ct.frames[0]; f < b.frame_count; f++) {
            double phase = (f - ct.frames[0]) / (stride * 120.0);
            for (int side = 0; side < 2; side++)
                for (int j = 0; j < 3; j++) {
                    const sw_joint *jt = &b.skeleton.joints[sw_skeleton_find_joint(&b.skeleton, joints[side][j])];
                    double got = sign[j] * b.values[(size_t)f * 66 + (size_t)jt->first_channel + 1]; /* X */
                    double want = curve_at(c.people[1].deg[cond][j], c.sample_count, side ? phase : phase - 0.5);
                    worst = fmax(worst, fabs(got - want));
                }
        }
        ck_assert_msg(worst < 1.5, "%s: a leg channel is %.2f deg from the curve", sw_ramp_condition_name(cond), worst);
        sw_gen_contacts_free(&ct);
        sw_bvh_free(&b);
    }
    sw_bvh b;
    ck_assert_int_eq(sw_gen_curves_walk(&c, 2, SW_RAMP_LEVEL, &d, &b, NULL), SW_ERROR_INVALID_ARGUMENT);
    d.fps = 5;
    ck_assert_int_eq(sw_gen_curves_walk(&c, 0, SW_RAMP_LEVEL, &d, &b, NULL), SW_ERROR_INVALID_ARGUMENT);
    sw_gait_curves_free(&c);
}
END_TEST

/* The set: one walk per person and condition named by the person and the slope, a manifest
 * that names the source and reads back, the known contacts beside every file; the tool writes
 * the same and refuses the generator's options with --from-curves (exit 2). */
START_TEST(set_from_curves_and_the_tool) {
    char path[512], dir[256], sub[300], m[400], args[1400];
    ck_assert_ptr_nonnull(sw_test_temp_dir(dir, sizeof dir));
    snprintf(sub, sizeof sub, "%s/set", dir);
    fixture("two_people.json", path, sizeof path);
    snprintf(args, sizeof args, "gen --quiet --contacts --duration 3 --incline 12.5 --from-curves '%s' -o '%s'", path, sub);
    ck_assert_msg(sw_test_run_cli(args, g_out, sizeof g_out) == 0, "%s", g_out);
    snprintf(m, sizeof m, "%s/manifest.tsv", sub);
    sw_manifest man;
    sw_error err;
    ck_assert_int_eq(sw_manifest_read(m, &man, &err), SW_OK);
    ck_assert_int_eq(man.row_count, 6);
    ck_assert_str_eq(man.rows[0].subject, "P1");
    ck_assert_double_eq(man.rows[1].value, 12.5);
    ck_assert_double_eq(man.rows[2].value, -12.5);
    ck_assert_str_eq(man.rows[5].subject, "P-2");
    ck_assert_ptr_nonnull(strstr(man.rows[4].path, "P-2_12.5.bvh"));
    for (int i = 0; i < man.row_count; i++) {
        int *frames = NULL, count = 0;
        ck_assert_int_eq(sw_gait_contacts_read(man.rows[i].path, &frames, &count, &err), SW_OK);
        ck_assert_int_ge(count, 2);
        free(frames);
    }
    sw_manifest_free(&man);
    FILE *f = fopen(m, "r");
    ck_assert_ptr_nonnull(f);
    ck_assert_ptr_nonnull(fgets(g_out, sizeof g_out, f));
    fclose(f);
    ck_assert_msg(strstr(g_out, "real people's") && strstr(g_out, "two_people.json") && strstr(g_out, "12.5"), "%s", g_out);
    snprintf(args, sizeof args, "gen --people 3 --from-curves '%s' -o '%s'", path, sub);
    ck_assert_int_eq(sw_test_run_cli(args, g_out, sizeof g_out), 2);
    ck_assert_msg(strstr(g_out, "--people does not apply to --from-curves"), "%s", g_out);
    snprintf(args, sizeof args, "gen --incline 5 -o '%s'", sub);
    ck_assert_int_eq(sw_test_run_cli(args, g_out, sizeof g_out), 2);
    ck_assert_int_eq(sw_test_remove_dir(dir), 0);
}
END_TEST

/* ---- the realism table's arithmetic ---------------------------------------------------- */

/* A model fitted on the fixture's walks, compared with a reference built from the same
 * people's curves: at level the model's output is the level walks themselves (0 x the
 * difference), so their people-averaged curves are the people's mean curve, and with an SD of
 * 2 deg they lie within it over the whole stride (the contacts lie on whole frames, half a
 * frame from the curves' heel strikes: the fixture's knee changes by up to 1.3 deg a frame,
 * so up to 0.7 deg; the builder's cubic passes through the samples); the figures and the
 * report files are there. */
START_TEST(realism_matches_its_own_walks) {
    char path[1024], dir[256], set[300], m[400], ref[400], rep[400], args[4096];
    ck_assert_ptr_nonnull(sw_test_temp_dir(dir, sizeof dir));
    snprintf(set, sizeof set, "%s/set", dir);
    fixture("two_people.json", path, sizeof path);
    sw_gait_curves c;
    sw_error err;
    ck_assert_int_eq(sw_gait_curves_read_file(path, &c, &err), SW_OK);
    sw_curves_walk_desc d = {0};
    d.duration_s = 4;
    d.write_contacts = 1;
    ck_assert_int_eq(sw_gen_write_curves_set(&c, &d, path, set, NULL, &err), SW_OK);
    snprintf(m, sizeof m, "%s/manifest.tsv", set);
    snprintf(ref, sizeof ref, "%s/ref.csv", dir);
    FILE *f = fopen(ref, "w");
    ck_assert_ptr_nonnull(f);
    fprintf(f, "condition,phase_pct,hip_flexion_mean_deg,hip_flexion_sd_deg,knee_flexion_mean_deg,knee_flexion_sd_deg,"
               "ankle_dorsiflexion_mean_deg,ankle_dorsiflexion_sd_deg\n");
    const int n = c.sample_count;
    for (int cond = 0; cond < 3; cond++)
        for (int k = 0; k < n; k++) {
            fprintf(f, "%s,%.6f", sw_ramp_condition_name(cond), 100.0 * k / (n - 1));
            for (int j = 0; j < 3; j++)
                fprintf(f, ",%.6f,2", 0.5 * (c.people[0].deg[cond][j][k] + c.people[1].deg[cond][j][k]));
            fputc('\n', f);
        }
    fclose(f);
    sw_model *model = sw_test_fit_manifest(m);
    sw_reference_curves r;
    ck_assert_int_eq(sw_reference_curves_read_file(ref, &r, &err), SW_OK);
    sw_realism real;
    ck_assert_msg(sw_realism_run(model, m, &r, NULL, &real, &err) == SW_OK, "%s", err.message);
    ck_assert_int_eq(real.people, 2);
    ck_assert_double_eq(real.slope_deg[SW_RAMP_INCLINE], 10.6);
    for (int j = 0; j < 3; j++) {
        ck_assert_double_eq(real.figures[SW_RAMP_LEVEL][j].share_within_sd, 1.0);
        ck_assert_double_eq(real.figures[SW_RAMP_LEVEL][j].change_rms_deg, 0.0);
        for (int cond = 1; cond < 3; cond++) {
            const sw_realism_figures *g = &real.figures[cond][j];
            ck_assert(g->share_within_sd >= 0 && g->share_within_sd <= 1 && isfinite(g->change_rms_deg));
            ck_assert(g->change_corr >= -1 && g->change_corr <= 1);
        }
    }
    snprintf(rep, sizeof rep, "%s/report", dir);
    ck_assert_int_eq(sw_realism_write_report(&real, rep, &err), SW_OK);
    snprintf(path, sizeof path, "%s/realism_decline_knee.svg", rep);
    f = fopen(path, "r");
    ck_assert_ptr_nonnull(f);
    fclose(f);
    sw_realism_free(&real);
    sw_reference_curves_free(&r);
    sw_model_destroy(model);
    sw_gait_curves_free(&c);
    /* the tool: the same table, Markdown and JSON; bad arguments exit 2, a bad reference 1 */
    snprintf(path, sizeof path, "%s/m.swm", dir);
    snprintf(args, sizeof args, "fit --quiet '%s' -o '%s' && '%s' compare --quiet --markdown '%s' '%s' '%s'", m, path,
             SW_CLI_PATH, path, m, ref);
    ck_assert_msg(sw_test_run_cli(args, g_out, sizeof g_out) == 0, "%s", g_out);
    ck_assert_msg(strstr(g_out, "| level (0 deg) | hip | 1.00 / 1.00 / 1.00 | - | - |"), "%s", g_out);
    snprintf(args, sizeof args, "compare --quiet --json '%s' '%s' '%s'", path, m, ref);
    ck_assert_int_eq(sw_test_run_cli(args, g_out, sizeof g_out), 0);
    ck_assert_msg(strstr(g_out, "\"condition\": \"decline\", \"slope_deg\": -10.6") && strstr(g_out, "\"change_corr\""),
                  "%s", g_out);
    snprintf(args, sizeof args, "compare '%s' '%s'", path, m);
    ck_assert_int_eq(sw_test_run_cli(args, g_out, sizeof g_out), 2);
    snprintf(args, sizeof args, "compare --quiet '%s' '%s' '%s'", path, m, m);
    ck_assert_int_eq(sw_test_run_cli(args, g_out, sizeof g_out), 1);
    ck_assert_int_eq(sw_test_remove_dir(dir), 0);
}
END_TEST

Suite *sw_curves_suite(void) {
    Suite *s = suite_create("curves");
    TCase *json = tcase_create("json");
    tcase_add_test(json, json_values_and_positions);
    tcase_add_loop_test(json, json_errors_name_line_and_column, 0, (int)(sizeof bad_json / sizeof bad_json[0]));
    tcase_add_test(json, json_nul_byte_and_depth);
    suite_add_tcase(s, json);
    TCase *read = tcase_create("read");
    tcase_add_test(read, people_fixture_reads_back);
    tcase_add_loop_test(read, bad_people_files_name_person_and_field, 0, (int)(sizeof bad_people / sizeof bad_people[0]));
    tcase_add_test(read, people_from_memory_and_missing_file);
    tcase_add_test(read, reference_reads_and_refuses);
    suite_add_tcase(s, read);
    TCase *walks = tcase_create("walks");
    tcase_set_timeout(walks, 120);
    tcase_add_test(walks, walk_channels_are_the_curves);
    tcase_add_test(walks, set_from_curves_and_the_tool);
    tcase_add_test(walks, realism_matches_its_own_walks);
    suite_add_tcase(s, walks);
    return s;
}
