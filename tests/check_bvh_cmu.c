/*
 * The BVH reader on the real CMU captures (../shared/data/cmu, read in place; skipped with a
 * message when absent): every file reads, the facts of data/README.md hold, and every value
 * equals strtod's result for the same text, bit for bit.
 */
#define _POSIX_C_SOURCE 200809L /* opendir, strtok_r */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"

Suite *sw_bvh_cmu_suite(void);

/* Reads CMU file `name` or skips (returns 0) when the folder is absent. */
static int read_cmu(const char *name, sw_bvh *bvh) {
    char path[1024];
    if (!sw_test_cmu_path(name, path, sizeof path)) {
        sw_test_skip("bvh_cmu", "the CMU folder is absent (set SW_CMU_DIR)");
        return 0;
    }
    sw_error err;
    sw_result r = sw_bvh_read_file(path, NULL, bvh, &err);
    ck_assert_msg(r == SW_OK, "%s:%d:%d: %s", err.file, err.line, err.column, err.message);
    return 1;
}

START_TEST(test_every_file_reads) {
    const char *dir = sw_test_cmu_dir();
    if (!dir) {
        sw_test_skip("bvh_cmu", "the CMU folder is absent (set SW_CMU_DIR)");
        return;
    }
    DIR *d = opendir(dir);
    ck_assert_ptr_nonnull(d);
    int files = 0;
    struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        size_t n = strlen(e->d_name);
        if (n < 5 || strcmp(e->d_name + n - 4, ".bvh") != 0) continue;
        char path[1024];
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        sw_bvh bvh;
        sw_error err;
        sw_result r = sw_bvh_read_file(path, NULL, &bvh, &err);
        ck_assert_msg(r == SW_OK, "%s:%d:%d: %s", err.file, err.line, err.column, err.message);
        ck_assert_int_gt(bvh.frame_count, 100);
        ck_assert(bvh.frame_time > 0.008 && bvh.frame_time < 0.0084);
        sw_bvh_free(&bvh);
        files++;
    }
    closedir(d);
    int listed = 0;
    while (sw_test_cmu_all[listed]) listed++;
    ck_assert_int_ge(files, listed);
}
END_TEST

static void assert_channels(const sw_joint *j, const sw_channel_type *want, int n) {
    ck_assert_int_eq(j->channel_count, n);
    for (int c = 0; c < n; c++)
        ck_assert_msg(j->channels[c] == want[c], "joint %s channel %d is %s", j->name, c,
                      sw_channel_type_name(j->channels[c]));
}

static const sw_channel_type root_layout[6] = {SW_CHANNEL_XPOSITION, SW_CHANNEL_YPOSITION,
                                               SW_CHANNEL_ZPOSITION, SW_CHANNEL_ZROTATION,
                                               SW_CHANNEL_YROTATION, SW_CHANNEL_XROTATION};

START_TEST(test_35_01) {
    sw_bvh bvh;
    if (!read_cmu("35_01", &bvh)) return;
    ck_assert_int_eq(bvh.skeleton.joint_count, 43);
    ck_assert_int_eq(bvh.skeleton.channel_count, 132);
    ck_assert_int_eq(bvh.frame_count, 359);
    ck_assert(bvh.frame_time == 0.00833333);
    ck_assert_str_eq(bvh.skeleton.joints[0].name, "hip");
    /* the first and the last number of the file, as written */
    ck_assert(bvh.values[0] == 23.8651);
    ck_assert(bvh.values[(size_t)359 * 132 - 1] == -12.4957);
    sw_bvh_free(&bvh);
}
END_TEST

/* The Daz-friendly files: 43 joints, 132 channels, the README's channel layouts and chains. */
START_TEST(test_daz_files) {
    const char *name = sw_test_cmu_all[_i];
    if (strcmp(name, "131_01_max") == 0) return;
    sw_bvh bvh;
    if (!read_cmu(name, &bvh)) return;
    const sw_skeleton *sk = &bvh.skeleton;
    ck_assert_int_eq(sk->joint_count, 43);
    ck_assert_int_eq(sk->channel_count, 132);
    assert_channels(&sk->joints[0], root_layout, 6);
    static const sw_channel_type zxy[3] = {SW_CHANNEL_ZROTATION, SW_CHANNEL_XROTATION, SW_CHANNEL_YROTATION};
    for (int i = 1; i < sk->joint_count; i++) {
        assert_channels(&sk->joints[i], zxy, 3);
        ck_assert_int_eq(sk->joints[i].first_channel, 6 + 3 * (i - 1));
        ck_assert_int_lt(sk->joints[i].parent, i);
    }
    static const char *const leg[] = {"hip", "rButtock", "rThigh", "rShin", "rFoot"};
    for (int k = 1; k < 5; k++) {
        int j = sw_skeleton_find_joint(sk, leg[k]);
        ck_assert_int_ge(j, 0);
        ck_assert_str_eq(sk->joints[sk->joints[j].parent].name, leg[k - 1]);
    }
    ck_assert(sk->joints[sw_skeleton_find_joint(sk, "abdomen")].offset[1] == 20.6881);
    sw_bvh_free(&bvh);
}
END_TEST

START_TEST(test_131_01_max) {
    sw_bvh bvh;
    if (!read_cmu("131_01_max", &bvh)) return;
    const sw_skeleton *sk = &bvh.skeleton;
    ck_assert_int_eq(sk->joint_count, 31);
    ck_assert_int_eq(sk->channel_count, 6 + 30 * 3);
    ck_assert_int_eq(bvh.frame_count, 994);
    ck_assert(bvh.frame_time == .0083333);
    ck_assert_str_eq(sk->joints[0].name, "Hips");
    assert_channels(&sk->joints[0], root_layout, 6);
    int zyx = 0, zxy = 0;
    for (int i = 0; i < sk->joint_count; i++) {
        sw_rotation_order o;
        ck_assert(sw_joint_rotation_order(&sk->joints[i], &o));
        zyx += o == SW_ORDER_ZYX;
        zxy += o == SW_ORDER_ZXY;
    }
    ck_assert_int_gt(zyx, 0);
    ck_assert_int_gt(zxy, 0);
    ck_assert_int_eq(zyx + zxy, 31);
    sw_bvh_free(&bvh);
}
END_TEST

/* An independent tokenizer: the motion numbers of a file via strtok_r and strtod. */
static double *strtod_motion(const char *path, size_t *count) {
    FILE *f = fopen(path, "rb");
    ck_assert_ptr_nonnull(f);
    fseek(f, 0, SEEK_END);
    long size = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *text = malloc((size_t)size + 1);
    ck_assert_uint_eq(fread(text, 1, (size_t)size, f), (size_t)size);
    fclose(f);
    text[size] = '\0';
    char *s = strstr(text, "Frame Time:");
    ck_assert_ptr_nonnull(s);
    s = strpbrk(s, "\r\n");
    double *values = malloc(((size_t)size / 2 + 1) * sizeof *values);
    size_t n = 0;
    char *save = NULL;
    for (char *tok = strtok_r(s, " \t\r\n", &save); tok; tok = strtok_r(NULL, " \t\r\n", &save)) {
        char *end;
        values[n++] = strtod(tok, &end);
        ck_assert_msg(*end == '\0', "strtod stops inside '%s'", tok);
    }
    free(text);
    *count = n;
    return values;
}

START_TEST(test_values_bit_exact) {
    const char *name = sw_test_cmu_all[_i];
    char path[1024];
    sw_bvh bvh;
    if (!read_cmu(name, &bvh)) return;
    sw_test_cmu_path(name, path, sizeof path);
    size_t n = 0;
    double *want = strtod_motion(path, &n);
    ck_assert_uint_eq(n, (size_t)bvh.frame_count * (size_t)bvh.skeleton.channel_count);
    for (size_t i = 0; i < n; i++)
        ck_assert_msg(memcmp(&want[i], &bvh.values[i], sizeof want[i]) == 0, "%s value %zu: %.17g != %.17g",
                      name, i, bvh.values[i], want[i]);
    free(want);
    sw_bvh_free(&bvh);
}
END_TEST

Suite *sw_bvh_cmu_suite(void) {
    int files = 0;
    while (sw_test_cmu_all[files]) files++;
    Suite *s = suite_create("bvh_cmu");
    TCase *tc = tcase_create("cmu");
    tcase_add_test(tc, test_every_file_reads);
    tcase_add_test(tc, test_35_01);
    tcase_add_loop_test(tc, test_daz_files, 0, files);
    tcase_add_test(tc, test_131_01_max);
    tcase_add_loop_test(tc, test_values_bit_exact, 0, files);
    suite_add_tcase(s, tc);
    return s;
}
