/* The offline fit (sw_fit_run) end to end on generated walks: design errors with the file and
 * the reason, the selection and the lines on a default-like set, the model (deterministic,
 * small, loadable), a custom parameter, downhill, other bone lengths, the report, and the
 * method's promise: a person left out of the fit gets a 20-degree walk from their level walk
 * that is closer to their own 20-degree walk than the level walk is. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "fit/reference.h"
#include "test_util.h"

Suite *sw_fit_suite(void);

/* ---------------------------------------------------------------------------------------
 * The fixture: one default-like set (6 people x 0, 5, 10, 15, 20 degrees, 8 s clips instead
 * of 20 s to keep the suite fast; the fit only uses one cycle per clip) and its fit, made
 * once per process (unchecked fixture) and read by every test.
 * ------------------------------------------------------------------------------------- */

enum { SET_PEOPLE = 6 };
static const double set_slopes[] = {0, 5, 10, 15, 20};
static sw_gen_desc g_desc;
static char g_dir[64];          /* the temp dir of the whole suite */
static char g_set[128];         /* g_dir/set: the generated files */
static char g_manifest[192];
static sw_fit g_fit;
static sw_result g_fit_result = SW_ERROR_INVALID_ARGUMENT;
static sw_error g_fit_err;
static unsigned char *g_bytes;  /* the model of g_fit */
static size_t g_size;

static void set_file(char *buf, size_t size, const char *name) { snprintf(buf, size, "%s/%s", g_set, name); }

static void setup_set(void) {
    memset(&g_desc, 0, sizeof g_desc);
    g_desc.seed = 1;
    g_desc.people = SET_PEOPLE;
    g_desc.slope_count = 5;
    g_desc.slopes_deg = set_slopes;
    g_desc.duration_s = 8.0;
    if (!sw_test_temp_dir(g_dir, sizeof g_dir)) return;
    snprintf(g_set, sizeof g_set, "%s/set", g_dir);
    snprintf(g_manifest, sizeof g_manifest, "%s/manifest.tsv", g_set);
    sw_error err;
    if (sw_gen_write_set(&g_desc, g_set, NULL, &err) != SW_OK) {
        g_fit_err = err;
        return;
    }
    g_fit_result = sw_fit_run(g_manifest, NULL, &g_fit, &g_fit_err);
    if (g_fit_result == SW_OK) {
        sw_model_data data;
        sw_fit_model_data(&g_fit, &data);
        if (sw_model_write_memory(&data, &g_bytes, &g_size, &g_fit_err) != SW_OK) g_fit_result = g_fit_err.result;
    }
}

static void teardown_set(void) {
    sw_fit_free(&g_fit);
    free(g_bytes);
    g_bytes = NULL;
    sw_test_remove_dir(g_dir);
}

static void need_fit(void) {
    ck_assert_msg(g_fit_result == SW_OK, "the fixture's fit failed: %s: %s", g_fit_err.file, g_fit_err.message);
}

static void write_text(const char *path, const char *text) {
    FILE *f = fopen(path, "w");
    ck_assert_ptr_nonnull(f);
    fputs(text, f);
    ck_assert_int_eq(fclose(f), 0);
}

/* A fresh subdirectory of the suite's temp dir for one test. */
static void test_dir(char *buf, size_t size, const char *name) {
    snprintf(buf, size, "%s/%s", g_dir, name);
    ck_assert_int_eq(sw_test_remove_dir(buf), 0);
    ck_assert_int_eq(mkdir(buf, 0777), 0);
}

/* A manifest in dir whose rows are "subject value file" triples separated by ';', the file
 * relative to the generated set (or absolute). Returns the manifest's path in buf. */
static const char *write_manifest(const char *dir, const char *parameter, const char *rows, char *buf, size_t size) {
    char text[8192];
    int n = snprintf(text, sizeof text, "subject\t%s\tpath\n", parameter);
    char copy[4096];
    snprintf(copy, sizeof copy, "%s", rows);
    for (char *row = strtok(copy, ";"); row; row = strtok(NULL, ";")) {
        char subject[64], value[32], file[1024];
        ck_assert_int_eq(sscanf(row, " %63s %31s %1023s", subject, value, file), 3);
        char path[1200];
        if (file[0] == '/') snprintf(path, sizeof path, "%s", file);
        else set_file(path, sizeof path, file);
        n += snprintf(text + n, sizeof text - (size_t)n, "%s\t%s\t%s\n", subject, value, path);
        ck_assert_int_lt(n, (int)sizeof text);
    }
    snprintf(buf, size, "%s/manifest.tsv", dir);
    write_text(buf, text);
    return buf;
}

/* Runs the fit on a manifest that must fail, and checks the code, the file and a part of the
 * message. */
static void expect_fit_error(const char *manifest, const sw_fit_options *o, sw_result code, const char *file,
                             const char *says) {
    sw_fit fit;
    sw_error err;
    memset(&err, 0, sizeof err);
    sw_result r = sw_fit_run(manifest, o, &fit, &err);
    ck_assert_msg(r == code, "expected %s, got %s: %s: %s", sw_result_string(code), sw_result_string(r), err.file,
                  err.message);
    ck_assert_int_eq(err.result, code);
    ck_assert_msg(strcmp(err.file, file) == 0, "the error names '%s', expected '%s' (%s)", err.file, file, err.message);
    ck_assert_msg(strstr(err.message, says), "the message '%s' does not say '%s'", err.message, says);
    /* the output is zeroed on failure: freeing it is harmless */
    ck_assert_int_eq(fit.sample_count, 0);
    ck_assert_ptr_null(fit.samples);
    sw_fit_free(&fit);
}

/* ---------------------------------------------------------------------------------------
 * Design errors
 * ------------------------------------------------------------------------------------- */

START_TEST(missing_bvh_file) {
    char dir[256], m[320];
    test_dir(dir, sizeof dir, "missing");
    write_manifest(dir, "slope_deg", "p1 0 p1_0.bvh; p1 5 /nonexistent/p1_5.bvh; p2 0 p2_0.bvh; p2 5 p2_5.bvh", m,
                   sizeof m);
    expect_fit_error(m, NULL, SW_ERROR_IO, "/nonexistent/p1_5.bvh", "cannot open the file");
}
END_TEST

START_TEST(unreadable_bvh_file) {
    char dir[256], m[320], bad[320], rows[1024];
    test_dir(dir, sizeof dir, "unreadable");
    snprintf(bad, sizeof bad, "%s/not_a_bvh.bvh", dir);
    write_text(bad, "subject\tslope_deg\tpath\nthis is a manifest, not motion\n");
    snprintf(rows, sizeof rows, "p1 0 p1_0.bvh; p1 5 p1_5.bvh; p2 0 %s; p2 5 p2_5.bvh", bad);
    write_manifest(dir, "slope_deg", rows, m, sizeof m);
    expect_fit_error(m, NULL, SW_ERROR_NOT_BVH, bad, "");
}
END_TEST

START_TEST(duplicate_row) {
    char dir[256], m[320];
    test_dir(dir, sizeof dir, "duplicate");
    write_manifest(dir, "slope_deg", "p1 0 p1_0.bvh; p1 5 p1_5.bvh; p1 5 p1_10.bvh; p2 0 p2_0.bvh; p2 5 p2_5.bvh", m,
                   sizeof m);
    sw_fit fit;
    sw_error err;
    ck_assert_int_eq(sw_fit_run(m, NULL, &fit, &err), SW_ERROR_DUPLICATE_NAME);
    ck_assert_str_eq(err.file, m);
    ck_assert_int_eq(err.line, 4); /* the header is line 1, the repeated row line 4 */
    ck_assert_msg(strstr(err.message, "a second row for p1 at 5 (first on line 3)"), "%s", err.message);
}
END_TEST

START_TEST(fewer_than_two_people) {
    char dir[256], m[320];
    test_dir(dir, sizeof dir, "one_person");
    write_manifest(dir, "slope_deg", "p1 0 p1_0.bvh; p1 5 p1_5.bvh; p1 10 p1_10.bvh", m, sizeof m);
    expect_fit_error(m, NULL, SW_ERROR_INVALID_ARGUMENT, m, "lists 1 person; the fit needs at least 2");
}
END_TEST

START_TEST(fewer_than_two_values) {
    char dir[256], m[320];
    test_dir(dir, sizeof dir, "one_value");
    write_manifest(dir, "slope_deg", "p1 0 p1_0.bvh; p2 0 p2_0.bvh; p3 0 p3_0.bvh", m, sizeof m);
    expect_fit_error(m, NULL, SW_ERROR_INVALID_ARGUMENT, m, "only one value of slope_deg; the fit needs at least 2");
}
END_TEST

START_TEST(person_without_level_walk) {
    char dir[256], m[320];
    test_dir(dir, sizeof dir, "no_level");
    write_manifest(dir, "slope_deg", "p1 0 p1_0.bvh; p1 5 p1_5.bvh; p2 5 p2_5.bvh; p2 10 p2_10.bvh", m, sizeof m);
    expect_fit_error(m, NULL, SW_ERROR_INVALID_ARGUMENT, m, "p2 has no level walk (slope_deg = 0)");
}
END_TEST

/* Skeletons that differ in joint 5 (LeftShoulder, child of Chest): its name, its parent (Neck
 * instead of Chest: written depth first, the joint order stays the same) and its channel
 * layout (X Y Z instead of Z X Y). The message names the first differing joint. */
static const struct {
    const char *what, *says;
} skeleton_variants[] = {
    {"name", "the skeleton differs: joint 5 is 'LeftClavicle' where the common skeleton has 'LeftShoulder'"},
    {"parent", "the skeleton differs: joint 'LeftShoulder' has parent 'Neck' where the common skeleton has 'Chest'"},
    {"channels", "the skeleton differs: joint 'LeftShoulder' has another channel layout than the common skeleton"},
};

START_TEST(skeletons_that_differ) {
    char dir[256], m[320], path[320], rows[1024], src[320];
    test_dir(dir, sizeof dir, skeleton_variants[_i].what);
    set_file(src, sizeof src, "p2_0.bvh");
    sw_bvh bvh;
    sw_error err;
    ck_assert_int_eq(sw_bvh_read_file(src, NULL, &bvh, &err), SW_OK);
    sw_joint *j5 = &bvh.skeleton.joints[5];
    ck_assert_str_eq(j5->name, "LeftShoulder");
    ck_assert_str_eq(bvh.skeleton.joints[j5->parent].name, "Chest");
    if (_i == 0) snprintf(j5->name, sizeof j5->name, "LeftClavicle");
    if (_i == 1) j5->parent = sw_skeleton_find_joint(&bvh.skeleton, "Neck");
    if (_i == 2)
        for (int k = 0; k < 3; k++) j5->channels[k] = (sw_channel_type)(SW_CHANNEL_XROTATION + k);
    snprintf(path, sizeof path, "%s/p2_0_%s.bvh", dir, skeleton_variants[_i].what);
    ck_assert_int_eq(sw_bvh_write_file(&bvh, path, NULL, &err), SW_OK);
    sw_bvh_free(&bvh);
    /* the written file really has the change at joint 5 and nowhere before it */
    ck_assert_int_eq(sw_bvh_read_file(path, NULL, &bvh, &err), SW_OK);
    ck_assert_int_eq(bvh.skeleton.joint_count, 21);
    ck_assert_str_eq(bvh.skeleton.joints[4].name, "Head");
    sw_bvh_free(&bvh);
    snprintf(rows, sizeof rows, "p1 0 p1_0.bvh; p1 5 p1_5.bvh; p2 0 %s; p2 5 p2_5.bvh", path);
    write_manifest(dir, "slope_deg", rows, m, sizeof m);
    expect_fit_error(m, NULL, SW_ERROR_INVALID_ARGUMENT, path, skeleton_variants[_i].says);
}
END_TEST

/* A 0.5 s clip (60 frames at 120 fps) holds at most one right-foot contact: no cycle. */
START_TEST(clip_without_a_cycle) {
    char dir[256], m[320], path[320], rows[1024], src[320];
    test_dir(dir, sizeof dir, "short");
    set_file(src, sizeof src, "p2_5.bvh");
    sw_bvh bvh;
    sw_error err;
    ck_assert_int_eq(sw_bvh_read_file(src, NULL, &bvh, &err), SW_OK);
    ck_assert_double_eq_tol(bvh.frame_time, 1.0 / 120.0, 1e-12);
    bvh.frame_count = 60;
    snprintf(path, sizeof path, "%s/p2_5_short.bvh", dir);
    ck_assert_int_eq(sw_bvh_write_file(&bvh, path, NULL, &err), SW_OK);
    sw_bvh_free(&bvh);
    snprintf(rows, sizeof rows, "p1 0 p1_0.bvh; p1 5 p1_5.bvh; p2 0 p2_0.bvh; p2 5 %s", path);
    write_manifest(dir, "slope_deg", rows, m, sizeof m);
    expect_fit_error(m, NULL, SW_ERROR_FRAME_MISMATCH, path, "a cycle needs 2");
}
END_TEST

/* With --min-corr 1 no component is kept (0.9999 is not enough: the best component of this
 * set has |r| = 0.99994); the message gives the best one, which is the component of largest
 * |r| in the fixture's fit of the same data (same numbers, same r). */
START_TEST(no_component_reaches_min_corr) {
    need_fit();
    const sw_fit_side *side = &g_fit.sides[0];
    int best = 0;
    for (int k = 1; k < g_fit.pca.component_count; k++)
        if (fabs(side->r[k]) > fabs(side->r[best])) best = k;
    ck_assert_msg(fabs(side->r[best]) < 1.0, "the best |r| is %.17g", fabs(side->r[best]));
    char says[160];
    snprintf(says, sizeof says,
             "no component has |r| >= 1.00 against slope_deg on the uphill side; the best is component %d with r = %.3f",
             best + 1, side->r[best]);
    sw_fit_options o = {0};
    o.min_corr = 1.0;
    expect_fit_error(g_manifest, &o, SW_ERROR_INVALID_ARGUMENT, g_manifest, says);
}
END_TEST

/* ---------------------------------------------------------------------------------------
 * The default-like set
 * ------------------------------------------------------------------------------------- */

START_TEST(default_like_set_selection_and_lines) {
    need_fit();
    const sw_fit *f = &g_fit;
    ck_assert_int_eq(f->person_count, 6);
    ck_assert_int_eq(f->sample_count, 30);
    ck_assert_int_eq(f->frames, SW_FIT_DEFAULT_FRAMES);
    ck_assert_int_eq(f->channels, 66);
    ck_assert_int_eq(f->pca.component_count, 8);
    ck_assert_int_eq(f->side_count, 1);
    ck_assert_double_eq(f->parameter_min, 0.0);
    ck_assert_double_eq(f->parameter_max, 20.0);
    ck_assert(f->samples[f->reference_sample].value == 0.0); /* the reference is a level walk */
    const sw_fit_side *s = &f->sides[0];
    ck_assert_int_eq(s->side, 0);
    ck_assert_int_eq(s->value_count, 5);
    for (int q = 0; q < 5; q++) ck_assert_double_eq(s->values[q], set_slopes[q]);
    /* the selection is exactly the components at or over the threshold, in order */
    ck_assert_int_ge(s->selected_count, 1);
    int q = 0;
    for (int k = 0; k < f->pca.component_count; k++) {
        if (fabs(s->r[k]) < 0.7) continue;
        ck_assert_int_lt(q, s->selected_count);
        ck_assert_int_eq(s->selected[q], k);
        ck_assert_double_eq(s->selected_r[q], s->r[k]);
        ck_assert_double_eq(s->selected_slope[q], s->slope[k]);
        q++;
    }
    ck_assert_int_eq(q, s->selected_count);
    /* the people-averaged scores of a PCA of centred data average to 0 over all samples;
     * every value has 6 samples, so the 5 averages also sum to 0 */
    for (int k = 0; k < f->pca.component_count; k++) {
        double sum = 0;
        for (int v = 0; v < 5; v++) sum += s->average_scores[v * f->pca.component_count + k];
        ck_assert_double_eq_tol(sum, 0.0, 1e-9 * sqrt(f->pca.variances[0]) * 5);
    }
    /* The cycle line: the generator lengthens each person's cycle by their own rate, drawn
     * around the real 1.52 %/deg (ten people's strides, Camargo et al. 2021) with the real
     * spread (1.07 %/deg), clipped at two spreads and never below 0.3 %/deg; six people's mean
     * rate lies within two standard errors (2 x 1.07 / sqrt(6) = 0.87) of 1.52 %/deg, and the
     * line's slope / intercept with it: 0.6..2.5 %/deg (measured 0.91); the level cycles are
     * 1.013 s +- 2 x 0.046 s. */
    printf("fit: %d of %d components selected; cycle %.4f s %+.5f s/deg (r = %.3f)\n", s->selected_count,
           f->pca.component_count, s->cycle_intercept, s->cycle_slope, s->cycle_r);
    ck_assert_double_gt(s->cycle_slope, 0.0);
    ck_assert_double_ge(s->cycle_slope / s->cycle_intercept, 0.006);
    ck_assert_double_le(s->cycle_slope / s->cycle_intercept, 0.025);
    ck_assert_double_ge(s->cycle_intercept, 0.92);
    ck_assert_double_le(s->cycle_intercept, 1.11);
    ck_assert_double_gt(s->cycle_r, 0.0);
    /* every sample's duration is its representative cycle's, a contact-to-contact span of about
     * a second (its pose is the mean of the clip's cycles, the default) */
    ck_assert_int_eq(f->cycles, SW_FIT_CYCLES_MEAN);
    for (int i = 0; i < f->sample_count; i++) {
        ck_assert_double_eq_tol(f->samples[i].duration, (f->samples[i].last_frame - f->samples[i].first_frame) / 120.0,
                                1e-9);
        ck_assert_double_ge(f->samples[i].duration, 0.9);
        ck_assert_double_le(f->samples[i].duration, 1.95); /* the slowest possible: 1.105 s x (1 + 20 x 3.66 %) */
        ck_assert_int_ge(f->samples[i].cycle_count, 4); /* 8 s of cycles of at most 1.65 s here, from a random phase */
    }
}
END_TEST

START_TEST(model_is_deterministic) {
    need_fit();
    sw_model_data data;
    sw_fit_model_data(&g_fit, &data);
    unsigned char *again;
    size_t size;
    sw_error err;
    ck_assert_int_eq(sw_model_write_memory(&data, &again, &size, &err), SW_OK);
    ck_assert_uint_eq(size, g_size);
    ck_assert_int_eq(memcmp(again, g_bytes, size), 0);
    free(again);
    /* a second fit of the same manifest gives the same bytes */
    sw_fit fit;
    ck_assert_int_eq(sw_fit_run(g_manifest, NULL, &fit, &err), SW_OK);
    sw_fit_model_data(&fit, &data);
    ck_assert_int_eq(sw_model_write_memory(&data, &again, &size, &err), SW_OK);
    ck_assert_uint_eq(size, g_size);
    ck_assert_int_eq(memcmp(again, g_bytes, size), 0);
    free(again);
    sw_fit_free(&fit);
}
END_TEST

START_TEST(model_loads_and_matches_the_fit) {
    need_fit();
    sw_model *model;
    ck_assert_int_eq(sw_model_load_memory(g_bytes, g_size, NULL, &model), SW_OK);
    sw_model_info info;
    sw_model_get_info(model, &info);
    ck_assert_uint_eq(info.file_size, g_size);
    ck_assert_int_eq(info.people_count, 6);
    ck_assert_int_eq(info.sample_count, 30);
    ck_assert_str_eq(info.parameter, "slope_deg");
    ck_assert_double_eq(info.parameter_min, 0.0);
    ck_assert_double_eq(info.parameter_max, 20.0);
    ck_assert_int_eq(info.frame_count, 40);
    ck_assert_int_eq(info.channel_count, 66);
    ck_assert_int_eq(info.joint_count, 21);
    ck_assert_int_eq(info.side_count, 1);
    ck_assert_double_eq(info.reference_duration, g_fit.samples[g_fit.reference_sample].duration);
    ck_assert_double_eq(info.dtw_band, 0.2);
    ck_assert_double_eq(info.dtw_slope_factor, 2.0);
    ck_assert_int_eq(info.dtw_max_run, 0);
    ck_assert_uint_eq(g_bytes[16] & 1u, 0u); /* no downhill flag */
    sw_model_side side;
    ck_assert_int_eq(sw_model_get_side(model, 0, &side), SW_OK);
    ck_assert(sw_model_get_side(model, 1, &side) != SW_OK || side.side == 0);
    ck_assert_int_eq(sw_model_get_side(model, 0, &side), SW_OK);
    const sw_fit_side *fs = &g_fit.sides[0];
    ck_assert_int_eq(side.component_count, fs->selected_count);
    for (int q = 0; q < side.component_count; q++) {
        ck_assert_int_eq(side.pca_index[q], fs->selected[q]);
        ck_assert_double_eq(side.r[q], fs->selected_r[q]);
        ck_assert_double_eq(side.intercept[q], fs->selected_intercept[q]);
        ck_assert_double_eq(side.slope[q], fs->selected_slope[q]);
    }
    ck_assert_double_eq(side.cycle_intercept, fs->cycle_intercept);
    ck_assert_double_eq(side.cycle_slope, fs->cycle_slope);
    /* the arrays are the fit's, rounded to float (relative 2^-24) */
    const size_t mc = 40 * 66;
    const float *ref = sw_model_reference(model), *mean = sw_model_mean(model);
    for (size_t i = 0; i < mc; i++) {
        ck_assert_double_eq_tol(ref[i], g_fit.reference[i], 1e-7 * (1 + fabs(g_fit.reference[i])));
        ck_assert_double_eq_tol(mean[i], g_fit.pca.mean[i], 1e-7 * (1 + fabs(g_fit.pca.mean[i])));
    }
    for (int q = 0; q < side.component_count; q++)
        for (size_t i = 0; i < mc; i++)
            ck_assert_double_eq_tol(side.components[q * mc + i], fs->selected_components[q * mc + i], 1e-7);
    /* the joints are the common skeleton's */
    for (int j = 0; j < 21; j++) {
        sw_model_joint mj;
        ck_assert_int_eq(sw_model_get_joint(model, j, &mj), SW_OK);
        ck_assert_str_eq(mj.name, g_fit.skeleton.joints[j].name);
        ck_assert_int_eq(mj.parent, g_fit.skeleton.joints[j].parent);
    }
    sw_model_destroy(model);
}
END_TEST

/* The real default set: 6 people x 9 slopes (-20..20) x 20 s, default options, so two sides.
 * docs/model-format.md: 40 x 66 floats per array (10.3 KB) for the reference, the mean and
 * each selected component of each side, plus the header, names, ranges and lines (under 6 KB);
 * the file is that size and never over 190 KB (2 + 2 x 8 arrays). */
START_TEST(default_set_model_size) {
    char dir[256], m[320];
    test_dir(dir, sizeof dir, "default");
    sw_gen_desc d = {0};
    sw_error err;
    ck_assert_int_eq(sw_gen_write_set(&d, dir, NULL, &err), SW_OK);
    snprintf(m, sizeof m, "%s/manifest.tsv", dir);
    sw_fit fit;
    ck_assert_msg(sw_fit_run(m, NULL, &fit, &err) == SW_OK, "%s: %s", err.file, err.message);
    sw_model_data data;
    sw_fit_model_data(&fit, &data);
    char path[320];
    snprintf(path, sizeof path, "%s/default.swm", dir);
    ck_assert_int_eq(sw_model_write_file(&data, path, &err), SW_OK);
    sw_model *model;
    ck_assert_int_eq(sw_model_load_file(path, NULL, &model), SW_OK);
    sw_model_info info;
    sw_model_get_info(model, &info);
    printf("default set: %d of %d components, model %zu bytes, cycle %.4f s %+.5f s/deg\n",
           fit.sides[0].selected_count, fit.pca.component_count, info.file_size, fit.sides[0].cycle_intercept,
           fit.sides[0].cycle_slope);
    int arrays = 2;
    for (int k = 0; k < fit.side_count; k++) arrays += fit.sides[k].selected_count;
    const size_t array_bytes = (size_t)40 * 66 * 4;
    ck_assert_uint_gt(info.file_size, arrays * array_bytes);
    ck_assert_uint_lt(info.file_size, arrays * array_bytes + 6 * 1024);
    ck_assert_uint_lt(info.file_size, 190 * 1024);
    ck_assert_int_eq(fit.side_count, 2);
    ck_assert_int_ge(fit.sides[0].selected_count, 1);
    ck_assert_int_ge(fit.sides[1].selected_count, 1);
    ck_assert_int_eq(info.sample_count, 54);
    sw_model_destroy(model);
    sw_fit_free(&fit);
}
END_TEST

/* Any scalar condition: the second column's header names it and the model keeps it. */
START_TEST(custom_parameter_name) {
    need_fit();
    char dir[256], m[320], rows[4096];
    test_dir(dir, sizeof dir, "mud");
    int n = 0;
    for (int p = 1; p <= SET_PEOPLE; p++)
        for (int v = 0; v < 5; v++)
            n += snprintf(rows + n, sizeof rows - (size_t)n, "p%d %g p%d_%g.bvh;", p, set_slopes[v], p, set_slopes[v]);
    write_manifest(dir, "mud_depth_cm", rows, m, sizeof m);
    sw_fit fit;
    sw_error err;
    ck_assert_msg(sw_fit_run(m, NULL, &fit, &err) == SW_OK, "%s: %s", err.file, err.message);
    ck_assert_str_eq(fit.parameter, "mud_depth_cm");
    /* the same numbers as the fixture's fit under another name */
    ck_assert_int_eq(fit.sides[0].selected_count, g_fit.sides[0].selected_count);
    ck_assert_double_eq(fit.sides[0].cycle_slope, g_fit.sides[0].cycle_slope);
    sw_model_data data;
    sw_fit_model_data(&fit, &data);
    unsigned char *bytes;
    size_t size;
    ck_assert_int_eq(sw_model_write_memory(&data, &bytes, &size, &err), SW_OK);
    sw_model *model;
    ck_assert_int_eq(sw_model_load_memory(bytes, size, NULL, &model), SW_OK);
    sw_model_info info;
    sw_model_get_info(model, &info);
    ck_assert_str_eq(info.parameter, "mud_depth_cm");
    sw_model_destroy(model);
    free(bytes);
    sw_fit_free(&fit);
}
END_TEST

/* Downhill: slopes -10..10 give two sides, each with its own selection and lines; the level
 * walks belong to both. */
START_TEST(downhill_has_its_own_side) {
    char dir[256], m[320];
    test_dir(dir, sizeof dir, "downhill");
    static const double slopes[] = {-10, -5, 0, 5, 10};
    sw_gen_desc d = {0};
    d.seed = 3;
    d.people = 5;
    d.slope_count = 5;
    d.slopes_deg = slopes;
    d.duration_s = 6.0;
    sw_error err;
    ck_assert_int_eq(sw_gen_write_set(&d, dir, NULL, &err), SW_OK);
    snprintf(m, sizeof m, "%s/manifest.tsv", dir);
    sw_fit fit;
    ck_assert_msg(sw_fit_run(m, NULL, &fit, &err) == SW_OK, "%s: %s", err.file, err.message);
    ck_assert_int_eq(fit.side_count, 2);
    ck_assert_double_eq(fit.parameter_min, -10.0);
    ck_assert_double_eq(fit.parameter_max, 10.0);
    const sw_fit_side *up = &fit.sides[0], *down = &fit.sides[1];
    ck_assert_int_eq(up->side, 0);
    ck_assert_int_eq(down->side, 1);
    ck_assert_int_eq(up->value_count, 3);
    ck_assert_int_eq(down->value_count, 3);
    ck_assert_double_eq(up->values[0], 0.0);
    ck_assert_double_eq(up->values[2], 10.0);
    ck_assert_double_eq(down->values[0], -10.0);
    ck_assert_double_eq(down->values[2], 0.0);
    ck_assert_int_ge(up->selected_count, 1);
    ck_assert_int_ge(down->selected_count, 1);
    printf("downhill set: uphill %d components, cycle %+.5f s/deg; downhill %d components, cycle %+.5f s/deg\n",
           up->selected_count, up->cycle_slope, down->selected_count, down->cycle_slope);
    /* The lines are fitted apart: the generator's cycle grows 0.8 %/deg uphill and 0.2 %/deg
     * downhill (|slope|), so the uphill line rises and the downhill line falls with the
     * parameter, and the downhill one is the flatter. */
    ck_assert_double_gt(up->cycle_slope, 0.0);
    ck_assert_double_lt(down->cycle_slope, 0.0);
    ck_assert_double_lt(fabs(down->cycle_slope), up->cycle_slope);
    int differ = up->selected_count != down->selected_count;
    for (int k = 0; k < fit.pca.component_count; k++) differ |= up->slope[k] != down->slope[k];
    ck_assert(differ);
    sw_model_data data;
    sw_fit_model_data(&fit, &data);
    unsigned char *bytes;
    size_t size;
    ck_assert_int_eq(sw_model_write_memory(&data, &bytes, &size, &err), SW_OK);
    ck_assert_uint_eq(bytes[16] & 1u, 1u); /* header flags bit 0: downhill */
    sw_model *model;
    ck_assert_int_eq(sw_model_load_memory(bytes, size, NULL, &model), SW_OK);
    sw_model_info info;
    sw_model_get_info(model, &info);
    ck_assert_int_eq(info.side_count, 2);
    sw_model_side side;
    ck_assert_int_eq(sw_model_get_side(model, 1, &side), SW_OK);
    ck_assert_int_eq(side.side, 1);
    ck_assert_int_eq(side.component_count, down->selected_count);
    ck_assert_double_eq(side.cycle_slope, down->cycle_slope);
    ck_assert_ptr_nonnull(sw_model_direction(model, 1));
    sw_model_destroy(model);
    free(bytes);
    sw_fit_free(&fit);
}
END_TEST

/* Bone lengths may differ: person 2's files with every offset and the root's translation
 * x 1.1 (a uniformly bigger person moving the same way). The common skeleton is the first
 * file's, the angles are kept and the root's translation is scaled back by the ratio of leg
 * lengths, 1/1.1: the fit sees the same numbers as for the unscaled files, up to the 9
 * significant digits the files hold. */
START_TEST(bone_lengths_may_differ) {
    need_fit();
    char dir[256], m[320], rows[8192];
    test_dir(dir, sizeof dir, "bones");
    int n = 0;
    for (int p = 1; p <= SET_PEOPLE; p++)
        for (int v = 0; v < 5; v++) {
            char name[64];
            snprintf(name, sizeof name, "p%d_%g.bvh", p, set_slopes[v]);
            if (p != 2) {
                n += snprintf(rows + n, sizeof rows - (size_t)n, "p%d %g %s;", p, set_slopes[v], name);
                continue;
            }
            char src[320], dst[400];
            set_file(src, sizeof src, name);
            snprintf(dst, sizeof dst, "%s/big_%s", dir, name);
            sw_bvh bvh;
            sw_error err;
            ck_assert_int_eq(sw_bvh_read_file(src, NULL, &bvh, &err), SW_OK);
            for (int j = 0; j < bvh.skeleton.joint_count; j++)
                for (int k = 0; k < 3; k++) {
                    bvh.skeleton.joints[j].offset[k] *= 1.1;
                    bvh.skeleton.joints[j].end_site[k] *= 1.1;
                }
            for (int f = 0; f < bvh.frame_count; f++)
                for (int c = 0; c < 3; c++) bvh.values[(size_t)f * 66 + (size_t)c] *= 1.1; /* Xposition..Zposition */
            ck_assert_int_eq(sw_bvh_write_file(&bvh, dst, NULL, &err), SW_OK);
            sw_bvh_free(&bvh);
            n += snprintf(rows + n, sizeof rows - (size_t)n, "p%d %g %s;", p, set_slopes[v], dst);
        }
    write_manifest(dir, "slope_deg", rows, m, sizeof m);
    sw_fit fit;
    sw_error err;
    ck_assert_msg(sw_fit_run(m, NULL, &fit, &err) == SW_OK, "%s: %s", err.file, err.message);
    /* the common character is p1's: the standard skeleton's thigh of 43 cm, not 47.3 */
    int leg = sw_skeleton_find_joint(&fit.skeleton, "RightLeg");
    ck_assert_double_eq_tol(fit.skeleton.joints[leg].offset[1], -43.0, 1e-9);
    ck_assert_int_ge(fit.sides[0].selected_count, 1);
    /* person 2's samples (rows 5..9) are their unscaled selves: the same cycle and, on the
     * common character, the same aligned values. Tolerance: the files hold 9 digits, so a
     * root position of ~100 cm carries ~1e-6 cm of rounding; 1e-4 leaves room for DTW's
     * interpolation of it and still catches a scale left in (10 % of ~100 cm). */
    double worst = 0;
    for (int i = 5; i < 10; i++) {
        ck_assert_int_eq(fit.samples[i].first_frame, g_fit.samples[i].first_frame);
        ck_assert_int_eq(fit.samples[i].last_frame, g_fit.samples[i].last_frame);
        for (size_t v = 0; v < 40 * 66; v++) {
            double e = fabs(fit.aligned[i * 40 * 66 + v] - g_fit.aligned[i * 40 * 66 + v]);
            if (e > worst) worst = e;
        }
        ck_assert_double_eq_tol(fit.samples[i].travel.ground_speed, g_fit.samples[i].travel.ground_speed, 1e-4);
    }
    ck_assert_double_lt(worst, 1e-4);
    sw_fit_free(&fit);
}
END_TEST

/* ---------------------------------------------------------------------------------------
 * The report
 * ------------------------------------------------------------------------------------- */

START_TEST(report_files) {
    need_fit();
    char dir[256], path[320];
    test_dir(dir, sizeof dir, "report");
    snprintf(path, sizeof path, "%s/sub/dir", dir); /* created if missing */
    sw_error err;
    ck_assert_msg(sw_report_write(&g_fit, path, &err) == SW_OK, "%s: %s", err.file, err.message);
    sw_test_check_report(&g_fit, path); /* the folders were made, the report is the fit's */
    ck_assert_int_eq(g_fit.sample_count, 30);
}
END_TEST

/* ---------------------------------------------------------------------------------------
 * The method's promise, on a person the fit never saw
 * ------------------------------------------------------------------------------------- */

enum { COMMON_FRAMES = 64 };

/* frames x 66 floats from a right contact to the next, resampled to COMMON_FRAMES: cycles of
 * different lengths compared phase by phase. */
static void resample(const float *values, int frames, double *out) {
    size_t n = (size_t)frames * 66;
    double *d = malloc(n * sizeof *d);
    ck_assert_ptr_nonnull(d);
    for (size_t i = 0; i < n; i++) d[i] = values[i];
    ck_assert_int_eq(sw_resample_cycle(d, frames, 66, COMMON_FRAMES, out), SW_OK);
    free(d);
}

/* A generated clip's representative cycle (prepared, resampled), anchored at the generator's
 * true contacts (known contacts): the phase anchor of the comparison. Returns the cycle's
 * first frame, which is one of them. */
static int cycle_of(const sw_bvh *bvh, const sw_gen_contacts *truth, double *out) {
    sw_level_cycle lc;
    sw_error err;
    sw_cycle_options o = {0};
    o.right_contacts = truth->frames;
    o.right_contact_count = truth->count;
    ck_assert_msg(sw_level_cycle_from_bvh(bvh, &o, 1.0, &lc, &err) == SW_OK, "%s", err.message);
    int on_truth = 0;
    for (int i = 0; i < truth->count; i++) on_truth |= truth->frames[i] == lc.first_frame;
    ck_assert(on_truth);
    resample(lc.values, lc.frame_count, out);
    int first = lc.first_frame;
    sw_level_cycle_free(&lc);
    return first;
}

/* RMS over the leg rotation channels (sw_leg_weights > 0) and the common frames, degrees. */
static double leg_rms(const double *a, const double *b, const double *w) {
    double sum = 0;
    int count = 0;
    for (int f = 0; f < COMMON_FRAMES; f++)
        for (int c = 0; c < 66; c++) {
            if (!(w[c] > 0)) continue;
            double d = a[f * 66 + c] - b[f * 66 + c];
            d -= 360.0 * floor((d + 180.0) / 360.0);
            sum += d * d;
            count++;
        }
    return sqrt(sum / count);
}

/* The mean cycle duration of a generated clip from its true contacts, seconds. */
static double mean_cycle(const sw_gen_contacts *c, double fps) {
    ck_assert_int_ge(c->count, 3);
    return (c->frames[c->count - 1] - c->frames[0]) / fps / (c->count - 1);
}

/* The synthesized walk's first cycle (frames 0 to its duration at 120 Hz, inclusive)
 * resampled onto COMMON_FRAMES x 66 in out. */
static void first_cycle_of(const sw_bvh *synth, double cycle_duration, double *out) {
    int n = (int)floor(cycle_duration * 120.0 + 0.5) + 1; /* frames 0..n-1: one cycle, inclusive */
    ck_assert_int_lt(n, synth->frame_count);
    float *first_cycle = malloc((size_t)n * 66 * sizeof *first_cycle);
    ck_assert_ptr_nonnull(first_cycle);
    for (size_t i = 0; i < (size_t)n * 66; i++) first_cycle[i] = (float)synth->values[i];
    resample(first_cycle, n, out);
    free(first_cycle);
}

/* The fitted people's mean ratio of their true clip-mean cycle at `slope` to their level one. */
static double fitted_people_stretch(double slope) {
    double ratio = 0.0;
    for (int p = 0; p < SET_PEOPLE; p++) {
        sw_bvh a, b;
        sw_gen_contacts ca, cb;
        ck_assert_int_eq(sw_gen_walk(&g_desc, p, 0.0, &a, &ca), SW_OK);
        ck_assert_int_eq(sw_gen_walk(&g_desc, p, slope, &b, &cb), SW_OK);
        ratio += mean_cycle(&cb, 120.0) / mean_cycle(&ca, 120.0) / SET_PEOPLE;
        sw_gen_contacts_free(&ca);
        sw_gen_contacts_free(&cb);
        sw_bvh_free(&a);
        sw_bvh_free(&b);
    }
    return ratio;
}

/*
 * The method's claim for people outside the fitted set: a person the fit never saw (generator person 6, 7, 8, 9: past the
 * set's 6) gets, from their own level walk, a 20-degree walk whose leg angles are closer to
 * their own generated 20-degree walk than their level walk is, with a longer cycle.
 *
 * Phase alignment: every cycle runs from a right-foot contact to the next, resampled to 64
 * frames. The level and true 20-degree cycles are their representative cycles
 * (sw_level_cycle_from_bvh), anchored at the detected contact, checked against the
 * generator's true contact. The synthesized cycle is the output's frames 0 .. T(20) x fps:
 * sw_synth starts the output at phase 0, the level cycle's own contact, so its phase is known
 * exactly. (Detecting the contact on the synthesized output instead is not a reliable
 * anchor: for persons 6 and 7 the detector fires 9-11 frames before the phase-0 frame, on a
 * slope pose played over level ground, which costs the comparison up to 3 degrees of RMS
 * that are timing, not pose.)
 */
START_TEST(a_person_left_out_gets_their_slope_walk) {
    need_fit();
    sw_model *model;
    ck_assert_int_eq(sw_model_load_memory(g_bytes, g_size, NULL, &model), SW_OK);
    const int person = SET_PEOPLE + _i;
    sw_bvh level, true20, synth;
    sw_gen_contacts level_truth, true20_truth;
    ck_assert_int_eq(sw_gen_walk(&g_desc, person, 0.0, &level, &level_truth), SW_OK);
    ck_assert_int_eq(sw_gen_walk(&g_desc, person, 20.0, &true20, &true20_truth), SW_OK);
    sw_synth_options so = {0};
    so.slope = 20.0;
    so.cycles = 2;
    so.no_ik = 1; /* the method's angles, before the feet are planted */
    so.right_contacts = level_truth.frames; /* the synthesized cycle starts at a true contact */
    so.right_contact_count = level_truth.count;
    sw_synth_result res;
    sw_error err;
    ck_assert_msg(sw_synth(model, &level, &so, &synth, &res, &err) == SW_OK, "%s", err.message);
    ck_assert_int_eq(res.clamped, 0);
    ck_assert_double_eq(res.slope_used, 20.0);

    double *c_level = malloc(3 * COMMON_FRAMES * 66 * sizeof(double));
    ck_assert_ptr_nonnull(c_level);
    double *c_true = c_level + COMMON_FRAMES * 66, *c_synth = c_true + COMMON_FRAMES * 66;
    cycle_of(&level, &level_truth, c_level);
    cycle_of(&true20, &true20_truth, c_true);
    first_cycle_of(&synth, res.cycle_duration, c_synth);
    double w[66];
    ck_assert_int_eq(sw_leg_weights(&level.skeleton, sw_skeleton_find_foot(&level.skeleton, 1),
                                    sw_skeleton_find_foot(&level.skeleton, 0), w),
                     SW_OK);
    double rms_level = leg_rms(c_level, c_true, w), rms_synth = leg_rms(c_synth, c_true, w);
    double t_true = mean_cycle(&true20_truth, 120.0), t_level = mean_cycle(&level_truth, 120.0);
    printf("person %d (left out): leg RMS to the true 20-deg walk: level %.3f deg, synthesized %.3f deg (%.2fx); "
           "cycle: level %.4f s (clip mean %.4f s), synth %.4f s, true 20 deg clip mean %.4f s (%+.2f %%)\n",
           person, rms_level, rms_synth, rms_synth / rms_level, res.own_duration, t_level, res.cycle_duration, t_true,
           100.0 * (res.cycle_duration - t_true) / t_true);
    /* Measured (seed 1, 8 s clips, 6-person fit): level -> synthesized RMS
     *   person 6: 13.32 -> 5.58 deg (0.42x)    person 7: 13.86 -> 5.51 deg (0.40x)
     *   person 8: 12.04 -> 4.99 deg (0.41x)    person 9: 12.47 -> 5.37 deg (0.43x)
     * Doing nothing gives 1.0x; the bound 0.6x keeps a quarter of headroom over the worst
     * person seen and still needs the method to remove 40 % of the difference. */
    ck_assert_double_lt(rms_synth, 0.6 * rms_level);
    /* The cycle: longer than the level one, by the line of the people the fit saw. A person's
     * own lengthening is their own (the generator draws it with the real spread between
     * people, 1.07 %/deg around 1.52 %/deg, so at 20 deg people differ by +-20 %; measured
     * here -10.0, -1.0, +10.9 and -2.3 %), and no mean-based model can know it: what the
     * method owes is the fitted people's mean. So the stretch at 20 deg lies within 2 % of the
     * six fitted people's mean ratio of their true 20-degree and level clip-mean cycles
     * (the line is fitted to one representative cycle per clip, whose 0.8-1.8 % variation
     * the clip means do not have). */
    ck_assert_double_gt(res.cycle_duration, res.own_duration);
    double ratio = fitted_people_stretch(20.0);
    printf("person %d: stretch at 20 deg %.4f, the fitted people's mean ratio %.4f\n", person,
           res.cycle_duration / res.own_duration, ratio);
    ck_assert_double_lt(fabs(res.cycle_duration / res.own_duration - ratio), 0.02 * ratio);
    /* the stretch is relative: T = T_own x T_line(20) / T_line(0), the fit's line (the
     * runtime keeps T in a float: 1e-6 relative) */
    const sw_fit_side *side = &g_fit.sides[0];
    double stretch = (side->cycle_intercept + 20.0 * side->cycle_slope) / side->cycle_intercept;
    ck_assert_double_eq_tol(res.cycle_duration / res.own_duration, stretch, 1e-6 * stretch);
    free(c_level);
    sw_gen_contacts_free(&level_truth);
    sw_gen_contacts_free(&true20_truth);
    sw_bvh_free(&level);
    sw_bvh_free(&true20);
    sw_bvh_free(&synth);
    sw_model_destroy(model);
}
END_TEST

/* ---------------------------------------------------------------------------------------
 * The reference level walk
 * ------------------------------------------------------------------------------------- */

/* Seven level cycles that are one shape plus constant offsets -2, 1, 0, -1, 2, 0, 3 (the mean
 * is the shape plus 3/7) and two slope cycles with offsets 0.4 and 0.5, nearer the mean than
 * any level cycle but not level. The four level cycles nearest the mean have offsets 0, 0, 1
 * and -1; of them the offset-0 ones have the least summed squared offset to the other level
 * cycles (the medoid), and of those two the first, index 2, is taken. The offset-0 cycles have
 * 30 frames, the others 28-32, so the resampled mean keeps the shape. */
START_TEST(reference_is_the_medoid_of_the_level_cycles_nearest_the_mean) {
    enum { N = 9, C = 2 };
    const double offsets[N] = {-2, 1, 0, -1, 2, 0, 3, 0.4, 0.5};
    const unsigned char level[N] = {1, 1, 1, 1, 1, 1, 1, 0, 0};
    const int lengths[N] = {28, 32, 30, 29, 31, 30, 31, 30, 30};
    double *cycles[N];
    int frames[N];
    for (int i = 0; i < N; i++) {
        frames[i] = lengths[i];
        cycles[i] = malloc((size_t)frames[i] * C * sizeof(double));
        for (int f = 0; f < frames[i]; f++) {
            double t = (double)f / (frames[i] - 1);
            cycles[i][f * C] = 20.0 * sin(2.0 * M_PI * t) + offsets[i];
            cycles[i][f * C + 1] = 10.0 * cos(2.0 * M_PI * t) + offsets[i];
        }
    }
    const double weights[C] = {1.0, 1.0};
    sw_dtw_options dopt = {0.2, 2.0, 0, SW_DTW_MERGE_DEFAULT};
    int chosen = -1;
    sw_error err;
    ck_assert_int_eq(sw__fit_choose_reference(cycles, frames, level, N, C, weights, &dopt, &chosen, &err), SW_OK);
    ck_assert_int_eq(chosen, 2);
    const unsigned char none[N] = {0};
    ck_assert_int_eq(sw__fit_choose_reference(cycles, frames, none, N, C, weights, &dopt, &chosen, &err),
                     SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(chosen, -1);
    for (int i = 0; i < N; i++) free(cycles[i]);
}
END_TEST

/* On the fixture set the choice is the medoid of all the level walks (the least summed DTW
 * cost to every other level walk, computed here pair by pair from the same prepared cycles:
 * the chosen cycle of each level clip, as the fit's samples record it). */
START_TEST(reference_is_the_medoid_on_the_fixture_set) {
    need_fit();
    const int n = g_fit.sample_count, C = g_fit.channels;
    double **cycles = calloc((size_t)n, sizeof *cycles);
    int *frames = calloc((size_t)n, sizeof *frames);
    unsigned char *level = calloc((size_t)n, 1);
    for (int i = 0; i < n; i++) {
        const sw_fit_sample *s = &g_fit.samples[i];
        if (s->value != 0.0) continue;
        level[i] = 1;
        sw_bvh bvh;
        sw_error err;
        ck_assert_int_eq(sw_bvh_read_file(s->path, NULL, &bvh, &err), SW_OK);
        frames[i] = s->last_frame - s->first_frame + 1;
        cycles[i] = malloc((size_t)frames[i] * (size_t)C * sizeof(double));
        memcpy(cycles[i], bvh.values + (size_t)s->first_frame * (size_t)C, (size_t)frames[i] * (size_t)C * sizeof(double));
        sw_cycle_travel travel;
        ck_assert_int_eq(sw_cycle_prepare(&bvh.skeleton, cycles[i], frames[i], bvh.frame_time, NULL, NULL, cycles[i],
                                          &travel, &err),
                         SW_OK);
        sw_bvh_free(&bvh);
    }
    int medoid = -1;
    double best = INFINITY;
    for (int i = 0; i < n; i++) {
        if (!level[i]) continue;
        double sum = 0.0;
        for (int k = 0; k < n; k++) {
            if (k == i || !level[k]) continue;
            sw_dtw_result d;
            sw_error err;
            ck_assert_int_eq(sw_dtw_align(cycles[i], frames[i], cycles[k], frames[k], C, g_fit.weights, &g_fit.dtw, &d, &err),
                             SW_OK);
            sum += d.cost;
            sw_dtw_result_free(&d);
        }
        if (sum < best) {
            best = sum;
            medoid = i;
        }
    }
    int chosen = -1;
    sw_error err;
    ck_assert_int_eq(sw__fit_choose_reference(cycles, frames, level, n, C, g_fit.weights, &g_fit.dtw, &chosen, &err),
                     SW_OK);
    ck_assert_int_eq(chosen, medoid);
    ck_assert_int_eq(g_fit.reference_sample, medoid);
    for (int i = 0; i < n; i++) free(cycles[i]);
    free(cycles);
    free(frames);
    free(level);
}
END_TEST

Suite *sw_fit_suite(void) {
    Suite *s = suite_create("fit");
    TCase *tc = tcase_create("fit");
    tcase_set_timeout(tc, 120);
    tcase_add_unchecked_fixture(tc, setup_set, teardown_set);
    tcase_add_test(tc, missing_bvh_file);
    tcase_add_test(tc, unreadable_bvh_file);
    tcase_add_test(tc, duplicate_row);
    tcase_add_test(tc, fewer_than_two_people);
    tcase_add_test(tc, fewer_than_two_values);
    tcase_add_test(tc, person_without_level_walk);
    tcase_add_loop_test(tc, skeletons_that_differ, 0, (int)(sizeof skeleton_variants / sizeof skeleton_variants[0]));
    tcase_add_test(tc, clip_without_a_cycle);
    tcase_add_test(tc, no_component_reaches_min_corr);
    tcase_add_test(tc, default_like_set_selection_and_lines);
    tcase_add_test(tc, model_is_deterministic);
    tcase_add_test(tc, model_loads_and_matches_the_fit);
    tcase_add_test(tc, default_set_model_size);
    tcase_add_test(tc, custom_parameter_name);
    tcase_add_test(tc, downhill_has_its_own_side);
    tcase_add_test(tc, bone_lengths_may_differ);
    tcase_add_test(tc, report_files);
    tcase_add_test(tc, reference_is_the_medoid_of_the_level_cycles_nearest_the_mean);
    tcase_add_test(tc, reference_is_the_medoid_on_the_fixture_set);
    tcase_add_loop_test(tc, a_person_left_out_gets_their_slope_walk, 0, 4);
    suite_add_tcase(s, tc);
    return s;
}
