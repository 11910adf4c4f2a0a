/*
 * The BVH writer: round trips of every CMU file (exact at 17 digits; within the bound of 9
 * significant digits by default), a hand-built skeleton with every channel layout and a
 * joint order that is not depth-first, the output's shape, argument checks and I/O errors.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"

Suite *sw_bvh_write_suite(void);

/* Writes bvh with `digits` into memory (via tmpfile); returns the malloc'ed NUL-terminated text. */
static char *write_text(const sw_bvh *bvh, int digits, size_t *size) {
    FILE *f = tmpfile();
    ck_assert_ptr_nonnull(f);
    sw_bvh_write_options opt = {0};
    opt.significant_digits = digits;
    sw_error err;
    sw_result r = sw_bvh_write_stream(bvh, f, &opt, &err);
    ck_assert_msg(r == SW_OK, "%s", err.message);
    long n = ftell(f);
    rewind(f);
    char *text = malloc((size_t)n + 1);
    ck_assert_uint_eq(fread(text, 1, (size_t)n, f), (size_t)n);
    text[n] = '\0';
    fclose(f);
    *size = (size_t)n;
    return text;
}

static void round_trip(const sw_bvh *in, int digits, sw_bvh *out) {
    size_t n;
    char *text = write_text(in, digits, &n);
    sw_error err;
    sw_result r = sw_bvh_read_memory(text, n, "written", NULL, out, &err);
    ck_assert_msg(r == SW_OK, "%d:%d: %s", err.line, err.column, err.message);
    free(text);
}

static int same_bits(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

/* Same names, parents, offsets, channels and End Sites; joints matched by name. */
static void assert_same_hierarchy(const sw_skeleton *a, const sw_skeleton *b) {
    ck_assert_int_eq(a->joint_count, b->joint_count);
    ck_assert_int_eq(a->channel_count, b->channel_count);
    for (int i = 0; i < a->joint_count; i++) {
        const sw_joint *ja = &a->joints[i];
        int k = sw_skeleton_find_joint(b, ja->name);
        ck_assert_msg(k >= 0, "joint %s is missing", ja->name);
        const sw_joint *jb = &b->joints[k];
        if (ja->parent < 0)
            ck_assert_int_eq(jb->parent, -1);
        else
            ck_assert_str_eq(a->joints[ja->parent].name, b->joints[jb->parent].name);
        for (int x = 0; x < 3; x++) ck_assert(same_bits(ja->offset[x], jb->offset[x]));
        ck_assert_int_eq(ja->channel_count, jb->channel_count);
        for (int c = 0; c < ja->channel_count; c++) ck_assert_int_eq(ja->channels[c], jb->channels[c]);
        ck_assert_int_eq(ja->has_end_site, jb->has_end_site);
        if (ja->has_end_site)
            for (int x = 0; x < 3; x++) ck_assert(same_bits(ja->end_site[x], jb->end_site[x]));
    }
}

/* Value of joint j's channel c in frame f, found through the joint's name in `bvh`. */
static double value_of(const sw_bvh *bvh, const char *joint, int c, int f) {
    int k = sw_skeleton_find_joint(&bvh->skeleton, joint);
    ck_assert_int_ge(k, 0);
    return bvh->values[(size_t)f * (size_t)bvh->skeleton.channel_count +
                       (size_t)(bvh->skeleton.joints[k].first_channel + c)];
}

START_TEST(test_cmu_round_trip) {
    const char *name = sw_test_cmu_all[_i];
    char path[1024];
    if (!sw_test_cmu_path(name, path, sizeof path)) {
        sw_test_skip("bvh_write", "the CMU folder is absent (set SW_CMU_DIR)");
        return;
    }
    sw_bvh in, exact, rounded;
    sw_error err;
    ck_assert_msg(sw_bvh_read_file(path, NULL, &in, &err) == SW_OK, "%s", err.message);

    /* 17 significant digits identify every double: the values come back bit for bit. */
    round_trip(&in, 17, &exact);
    assert_same_hierarchy(&in.skeleton, &exact.skeleton);
    ck_assert_int_eq(exact.frame_count, in.frame_count);
    ck_assert(same_bits(exact.frame_time, in.frame_time));
    size_t n = (size_t)in.frame_count * (size_t)in.skeleton.channel_count;
    ck_assert_mem_eq(exact.values, in.values, n * sizeof *in.values);

    /* 9 digits (the default): %.9g rounds to 9 significant digits, a relative error of at
     * most 5e-9, and reading back adds at most 2^-53 relative; 1e-8 bounds both with room.
     * (An absolute 1e-300 term covers subnormals, whose spacing is not relative; none here.) */
    round_trip(&in, 0, &rounded);
    assert_same_hierarchy(&in.skeleton, &rounded.skeleton);
    for (size_t i = 0; i < n; i++) {
        double a = in.values[i], b = rounded.values[i];
        ck_assert_msg(fabs(a - b) <= 1e-8 * fabs(a) + 1e-300, "%s value %zu: %.17g -> %.17g", name, i, a, b);
    }
    sw_bvh_free(&in);
    sw_bvh_free(&exact);
    sw_bvh_free(&rounded);
}
END_TEST

/* root -> a, b; a -> a1 (index 3: joints are parent-first but not depth-first), plus joints
 * with every channel count 0..6 in assorted orders. */
static void build_skeleton(sw_bvh *bvh) {
    static const struct {
        const char *name;
        int parent, count;
        sw_channel_type ch[6];
    } spec[] = {
        {"root",
         -1,
         6,
         {SW_CHANNEL_XPOSITION, SW_CHANNEL_YPOSITION, SW_CHANNEL_ZPOSITION, SW_CHANNEL_ZROTATION,
          SW_CHANNEL_XROTATION, SW_CHANNEL_YROTATION}},
        {"a", 0, 3, {SW_CHANNEL_YROTATION, SW_CHANNEL_ZROTATION, SW_CHANNEL_XROTATION}},
        {"mixamorig:b", 0, 0, {0}},
        {"a1", 1, 1, {SW_CHANNEL_YPOSITION}},
        {"a2", 3, 2, {SW_CHANNEL_XROTATION, SW_CHANNEL_ZPOSITION}},
        {"b1",
         2,
         4,
         {SW_CHANNEL_ZPOSITION, SW_CHANNEL_YROTATION, SW_CHANNEL_XPOSITION, SW_CHANNEL_ZROTATION}},
        {"b2",
         5,
         5,
         {SW_CHANNEL_YROTATION, SW_CHANNEL_XROTATION, SW_CHANNEL_ZROTATION, SW_CHANNEL_ZPOSITION,
          SW_CHANNEL_XPOSITION}},
        {"b3",
         2,
         6,
         {SW_CHANNEL_ZROTATION, SW_CHANNEL_YROTATION, SW_CHANNEL_XROTATION, SW_CHANNEL_ZPOSITION,
          SW_CHANNEL_YPOSITION, SW_CHANNEL_XPOSITION}},
    };
    enum { J = sizeof spec / sizeof spec[0] };
    sw_joint joints[J];
    memset(joints, 0, sizeof joints);
    int first = 0;
    for (int i = 0; i < J; i++) {
        snprintf(joints[i].name, sizeof joints[i].name, "%s", spec[i].name);
        joints[i].parent = spec[i].parent;
        joints[i].channel_count = spec[i].count;
        memcpy(joints[i].channels, spec[i].ch, sizeof spec[i].ch);
        joints[i].first_channel = first;
        first += spec[i].count;
        joints[i].offset[0] = 0.1 * i;
        joints[i].offset[1] = -1.0 / 3.0;
        joints[i].offset[2] = 1e-7 * i;
        joints[i].has_end_site = i >= 4;
        joints[i].end_site[1] = 2.0 / 3.0;
    }
    sw_skeleton sk = {J, first, joints};
    ck_assert_int_eq(sw_bvh_create(&sk, 3, 1.0 / 120.0, bvh), SW_OK);
    for (int k = 0; k < 3 * first; k++)
        bvh->values[k] = (k % 2 ? -1.0 : 1.0) * (k + 1) / 7.0 * pow(10.0, k % 9 - 4);
    bvh->values[1] = -0.0;
}

START_TEST(test_hand_built_round_trip) {
    sw_bvh in, out;
    build_skeleton(&in);
    round_trip(&in, 17, &out);
    assert_same_hierarchy(&in.skeleton, &out.skeleton);
    /* The file is depth first: a1 follows a, so the reader's joint order differs. */
    ck_assert_str_eq(out.skeleton.joints[2].name, "a1");
    ck_assert(same_bits(out.frame_time, 1.0 / 120.0));
    for (int f = 0; f < 3; f++)
        for (int i = 0; i < in.skeleton.joint_count; i++)
            for (int c = 0; c < in.skeleton.joints[i].channel_count; c++) {
                double a = value_of(&in, in.skeleton.joints[i].name, c, f);
                double b = value_of(&out, in.skeleton.joints[i].name, c, f);
                ck_assert_msg(same_bits(a, b), "%s channel %d frame %d: %.17g != %.17g",
                              in.skeleton.joints[i].name, c, f, a, b);
            }
    ck_assert(signbit(value_of(&out, "root", 1, 0)));
    sw_bvh_free(&out);
    /* Every precision reads back within half a unit of its last digit. */
    for (int digits = 1; digits <= 17; digits++) {
        round_trip(&in, digits, &out);
        double bound = 0.5 * pow(10.0, 1 - digits) * 1.0000001;
        for (int i = 0; i < in.skeleton.joint_count; i++)
            for (int c = 0; c < in.skeleton.joints[i].channel_count; c++) {
                double a = value_of(&in, in.skeleton.joints[i].name, c, 2);
                double b = value_of(&out, in.skeleton.joints[i].name, c, 2);
                ck_assert_msg(fabs(a - b) <= bound * fabs(a), "%d digits: %.17g -> %.17g", digits, a, b);
            }
        sw_bvh_free(&out);
    }
    sw_bvh_free(&in);
}
END_TEST

START_TEST(test_output_shape) {
    sw_bvh in;
    build_skeleton(&in);
    size_t n;
    char *text = write_text(&in, 0, &n);
    static const char head[] =
        "HIERARCHY\nROOT root\n{\n\tOFFSET 0 -0.3333333333333333 0\n\tCHANNELS 6 "
        "Xposition Yposition Zposition Zrotation Xrotation Yrotation\n\tJOINT a\n\t{\n";
    ck_assert_msg(strncmp(text, head, sizeof head - 1) == 0, "%.200s", text);
    ck_assert_ptr_nonnull(
        strstr(text, "\t\t\tEnd Site\n\t\t\t{\n\t\t\t\tOFFSET 0 0.6666666666666666 0\n\t\t\t}\n"));
    ck_assert_ptr_nonnull(
        strstr(text, "\tJOINT mixamorig:b\n\t{\n\t\tOFFSET 0.2 -0.3333333333333333 2e-07\n"));
    ck_assert_ptr_nonnull(strstr(text, "\t\tCHANNELS 0\n"));
    ck_assert_ptr_nonnull(strstr(text, "}\nMOTION\nFrames: 3\nFrame Time: 0.008333333333333333\n"));
    ck_assert_ptr_null(strchr(text, '\r'));
    /* three frame lines after the header, each with 27 numbers */
    const char *p = strstr(text, "Frame Time:");
    p = strchr(p, '\n') + 1;
    for (int f = 0; f < 3; f++) {
        const char *end = strchr(p, '\n');
        ck_assert_ptr_nonnull(end);
        int spaces = 0;
        for (const char *s = p; s < end; s++) spaces += *s == ' ';
        ck_assert_int_eq(spaces, 26);
        p = end + 1;
    }
    ck_assert_int_eq(*p, '\0');
    free(text);
    sw_bvh_free(&in);
}
END_TEST

START_TEST(test_invalid_input) {
    sw_bvh in;
    sw_error err;
    FILE *sink = tmpfile();
    build_skeleton(&in);
    ck_assert_int_eq(sw_bvh_write_stream(NULL, sink, NULL, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_bvh_write_stream(&in, NULL, NULL, &err), SW_ERROR_INVALID_ARGUMENT);
    sw_bvh_write_options opt = {18};
    ck_assert_int_eq(sw_bvh_write_stream(&in, sink, &opt, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_ptr_nonnull(strstr(err.message, "significant_digits"));

    sw_joint saved;
#define TRY(change, restore, phrase)                                                                         \
    do {                                                                                                     \
        change;                                                                                              \
        ck_assert_int_eq(sw_bvh_write_stream(&in, sink, NULL, &err), SW_ERROR_INVALID_ARGUMENT);             \
        ck_assert_msg(strstr(err.message, phrase) != NULL, "'%s' lacks '%s'", err.message, phrase);          \
        restore;                                                                                             \
    } while (0)
    sw_joint *j = in.skeleton.joints;
    saved = j[3];
    TRY(j[3].parent = 5, j[3] = saved, "parents come first");
    TRY(j[0].parent = 0, j[0].parent = -1, "parents come first");
    TRY(j[1].parent = -1, j[1].parent = 0, "parents come first");
    TRY(j[3].first_channel = 0, j[3] = saved, "shares channel");
    TRY(j[3].channel_count = 7, j[3] = saved, "outside 0 to 6");
    TRY(j[3].channels[0] = (sw_channel_type)9, j[3] = saved, "bad or repeated channel");
    TRY(strcpy(j[3].name, "a b"), j[3] = saved, "white space");
    TRY(strcpy(j[3].name, "root"), j[3] = saved, "two joints are named 'root'");
    TRY(j[3].offset[1] = INFINITY, j[3] = saved, "non-finite OFFSET");
    TRY(in.values[40] = NAN, in.values[40] = 0.0, "value 40 (frame 1, channel 13) is not finite");
    TRY(in.frame_time = 0.0, in.frame_time = 1.0 / 120.0, "frame time");
    TRY(in.skeleton.channel_count++, in.skeleton.channel_count--, "channels");
    ck_assert_int_eq(sw_bvh_write_stream(&in, sink, NULL, &err), SW_OK);
#undef TRY
    fclose(sink);
    sw_bvh_free(&in);
}
END_TEST

START_TEST(test_io_errors) {
    sw_bvh in;
    sw_error err;
    build_skeleton(&in);
    ck_assert_int_eq(sw_bvh_write_file(&in, "/nonexistent-dir/out.bvh", NULL, &err), SW_ERROR_IO);
    ck_assert_str_eq(err.file, "/nonexistent-dir/out.bvh");
    ck_assert_ptr_nonnull(strstr(err.message, "cannot create"));
    /* A real file: written, read back, removed. */
    char dir[256], path[512];
    ck_assert_ptr_nonnull(sw_test_temp_dir(dir, sizeof dir));
    snprintf(path, sizeof path, "%s/out.bvh", dir);
    ck_assert_int_eq(sw_bvh_write_file(&in, path, NULL, &err), SW_OK);
    sw_bvh back;
    ck_assert_int_eq(sw_bvh_read_file(path, NULL, &back, &err), SW_OK);
    assert_same_hierarchy(&in.skeleton, &back.skeleton);
    sw_bvh_free(&back);
    /* A stream that refuses writes (opened for reading): the failure is reported as I/O. */
    FILE *readonly = fopen(path, "rb");
    ck_assert_ptr_nonnull(readonly);
    ck_assert_int_eq(sw_bvh_write_stream(&in, readonly, NULL, &err), SW_ERROR_IO);
    ck_assert_ptr_nonnull(strstr(err.message, "writing the BVH failed"));
    fclose(readonly);
    /* Bad input is refused before the file is opened: the old file stays whole. */
    in.values[3] = NAN;
    ck_assert_int_eq(sw_bvh_write_file(&in, path, NULL, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_bvh_read_file(path, NULL, &back, &err), SW_OK);
    sw_bvh_free(&back);
    ck_assert_int_eq(sw_test_remove_dir(dir), 0);
    sw_bvh_free(&in);
}
END_TEST

Suite *sw_bvh_write_suite(void) {
    int files = 0;
    while (sw_test_cmu_all[files]) files++;
    Suite *s = suite_create("bvh_write");
    TCase *cmu = tcase_create("cmu");
    tcase_set_tags(cmu, SW_TEST_CMU_TAG);
    tcase_add_loop_test(cmu, test_cmu_round_trip, 0, files);
    suite_add_tcase(s, cmu);
    TCase *tc = tcase_create("write");
    tcase_add_test(tc, test_hand_built_round_trip);
    tcase_add_test(tc, test_output_shape);
    tcase_add_test(tc, test_invalid_input);
    tcase_add_test(tc, test_io_errors);
    suite_add_tcase(s, tc);
    return s;
}
