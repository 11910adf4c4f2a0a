/*
 * The BVH reader on small inputs: every malformed-file fixture in data/bad/ (one table row
 * each: result, line, a phrase of the message), in-memory good paths (rotation orders,
 * channel counts, line endings, exponents, keyword case, odd names), caps checked on big
 * inputs built in memory, exactness against strtod, an allocation failure inside the number
 * parser, and a truncate-and-flip fuzz loop.
 */
#include <dirent.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bvh_bad_cases.h"
#include "io/bvh_number.h"
#include "test_util.h"

Suite *sw_bvh_suite(void);

/* ---- helpers -------------------------------------------------------------------------- */

static sw_result read_text(const char *text, const sw_bvh_read_options *options, sw_bvh *out, sw_error *err) {
    return sw_bvh_read_memory(text, strlen(text), "mem.bvh", options, out, err);
}

static int is_zeroed(const sw_bvh *b) {
    static const sw_bvh zero = {0};
    return memcmp(b, &zero, sizeof zero) == 0;
}

/* A growable string for building inputs. */
typedef struct text_buf {
    char *s;
    size_t n, cap;
} text_buf;

static void tb_add(text_buf *t, const char *s) {
    size_t k = strlen(s);
    if (t->n + k + 1 > t->cap) {
        t->cap = (t->n + k + 1) * 2;
        t->s = realloc(t->s, t->cap);
        ck_assert_ptr_nonnull(t->s);
    }
    memcpy(t->s + t->n, s, k + 1);
    t->n += k;
}

static const char small_bvh[] = "HIERARCHY\n"
                                "ROOT hip\n"
                                "{\n"
                                "\tOFFSET 0 0 0\n"
                                "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"
                                "\tJOINT chest\n"
                                "\t{\n"
                                "\t\tOFFSET 0 10 0\n"
                                "\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n"
                                "\t\tEnd Site\n"
                                "\t\t{\n"
                                "\t\t\tOFFSET 0 5 0\n"
                                "\t\t}\n"
                                "\t}\n"
                                "\tJOINT leg\n"
                                "\t{\n"
                                "\t\tOFFSET 1.5 -2e1 .25\n"
                                "\t\tCHANNELS 2 Xrotation Yrotation\n"
                                "\t}\n"
                                "}\n"
                                "MOTION\n"
                                "Frames: 2\n"
                                "Frame Time: 0.0083333\n"
                                "1 2 3 4 5 6 7 8 9 10 11\n"
                                "-1 -2 -3 -4 -5 -6 -7 -8 -9 -10 -11\n";

/* ---- the malformed fixtures ----------------------------------------------------------- */

/* The table of fixtures and their verdicts is bvh_bad_cases.c (the tool's tests read it too). */

/* Every .bvh file in data/bad/ has a row, and every row a file: no fixture goes untested. */
START_TEST(test_every_fixture_has_a_row) {
    DIR *d = opendir(SW_TEST_DATA_DIR "/bad");
    ck_assert_ptr_nonnull(d);
    int files = 0;
    struct dirent *e;
    while ((e = readdir(d))) {
        size_t n = strlen(e->d_name);
        if (n < 5 || strcmp(e->d_name + n - 4, ".bvh") != 0) continue;
        int row = -1;
        for (int i = 0; i < sw_test_bad_bvh_count; i++)
            if (strlen(sw_test_bad_bvh_cases[i].fixture) == n - 4 &&
                strncmp(sw_test_bad_bvh_cases[i].fixture, e->d_name, n - 4) == 0)
                row = i;
        ck_assert_msg(row >= 0, "data/bad/%s has no row in bvh_bad_cases.c", e->d_name);
        files++;
    }
    closedir(d);
    ck_assert_int_eq(files, sw_test_bad_bvh_count);
    ck_assert_int_eq(sw_test_bad_bvh_count, 57); /* the count README.md and docs/bvh.md state */
}
END_TEST

START_TEST(test_bad_fixture) {
    const sw_test_bad_bvh *c = &sw_test_bad_bvh_cases[_i];
    char path[1024];
    snprintf(path, sizeof path, "%s/bad/%s.bvh", SW_TEST_DATA_DIR, c->fixture);
    sw_bvh bvh;
    memset(&bvh, 0x5a, sizeof bvh); /* garbage: the reader must zero it on failure */
    sw_error err;
    sw_result r = sw_bvh_read_file(path, NULL, &bvh, &err);
    ck_assert_msg(r == c->result, "%s: got %s (%s:%d:%d: %s), expected %s", c->fixture, sw_result_string(r),
                  err.file, err.line, err.column, err.message, sw_result_string(c->result));
    ck_assert_int_eq(err.result, c->result);
    ck_assert_msg(err.line == c->line, "%s: line %d, expected %d (%s)", c->fixture, err.line, c->line,
                  err.message);
    ck_assert_msg(c->line == 0 ? err.column == 0 : err.column >= 1, "%s: column %d", c->fixture, err.column);
    ck_assert_msg(strstr(err.message, c->phrase) != NULL, "%s: message '%s' lacks '%s'", c->fixture,
                  err.message, c->phrase);
    ck_assert_str_eq(err.file, path);
    ck_assert_msg(strstr(err.message, ".bvh") == NULL, "the message repeats the file: %s", err.message);
    ck_assert(is_zeroed(&bvh));
    sw_bvh_free(&bvh);
}
END_TEST

/* The same bytes from memory give the same verdict (the memory path has no NUL of its own). */
START_TEST(test_bad_fixture_memory) {
    const sw_test_bad_bvh *c = &sw_test_bad_bvh_cases[_i];
    char path[1024];
    snprintf(path, sizeof path, "%s/bad/%s.bvh", SW_TEST_DATA_DIR, c->fixture);
    FILE *f = fopen(path, "rb");
    ck_assert_ptr_nonnull(f);
    char *data = malloc(1 << 16);
    size_t n = fread(data, 1, 1 << 16, f);
    fclose(f);
    char *exact = malloc(n ? n : 1); /* exactly n bytes: ASan sees any read past them */
    memcpy(exact, data, n);
    free(data);
    sw_bvh bvh;
    sw_error err;
    sw_result r = sw_bvh_read_memory(exact, n, NULL, NULL, &bvh, &err);
    free(exact);
    ck_assert_int_eq(r, c->result);
    ck_assert_int_eq(err.line, c->line);
    ck_assert_str_eq(err.file, "<memory>");
    ck_assert(is_zeroed(&bvh));
}
END_TEST

START_TEST(test_allow_missing_frames) {
    char path[1024];
    snprintf(path, sizeof path, "%s/bad/fewer_frames_than_declared.bvh", SW_TEST_DATA_DIR);
    sw_bvh_read_options opt = {0};
    opt.allow_missing_frames = 1;
    sw_bvh bvh;
    sw_error err;
    ck_assert_int_eq(sw_bvh_read_file(path, &opt, &bvh, &err), SW_OK);
    ck_assert_int_eq(bvh.frame_count, 2);
    ck_assert(bvh.values[17] == 9.0);
    sw_bvh_free(&bvh);

    /* A last line cut short at the end of the text is dropped; complete frames stay. */
    char *text = malloc(sizeof small_bvh + 64);
    strcpy(text, small_bvh);
    strstr(text, "Frames: 2")[8] = '5';
    strcat(text, "7 7 7 7");
    ck_assert_int_eq(read_text(text, &opt, &bvh, &err), SW_OK);
    ck_assert_int_eq(bvh.frame_count, 2);
    ck_assert(bvh.values[21] == -11.0);
    sw_bvh_free(&bvh);
    /* Without the option it is a mismatch on the cut line. */
    ck_assert_int_eq(read_text(text, NULL, &bvh, &err), SW_ERROR_FRAME_MISMATCH);
    ck_assert_int_eq(err.line, 26);
    ck_assert_ptr_nonnull(strstr(err.message, "frame 3 has 4 numbers, the hierarchy declares 11"));
    /* A short line in the middle stays an error even with the option. */
    strcpy(text, small_bvh);
    strstr(text, "-5 -6")[2] = '\n';
    ck_assert_int_eq(read_text(text, &opt, &bvh, &err), SW_ERROR_FRAME_MISMATCH);
    free(text);
}
END_TEST

/* ---- good paths ----------------------------------------------------------------------- */

START_TEST(test_small_file) {
    sw_bvh bvh;
    sw_error err;
    ck_assert_int_eq(read_text(small_bvh, NULL, &bvh, &err), SW_OK);
    ck_assert_int_eq(bvh.skeleton.joint_count, 3);
    ck_assert_int_eq(bvh.skeleton.channel_count, 11);
    ck_assert_int_eq(bvh.frame_count, 2);
    ck_assert(bvh.frame_time == strtod("0.0083333", NULL));
    const sw_joint *j = bvh.skeleton.joints;
    ck_assert_str_eq(j[0].name, "hip");
    ck_assert_int_eq(j[0].parent, -1);
    ck_assert_int_eq(j[0].channel_count, 6);
    ck_assert_int_eq(j[0].channels[3], SW_CHANNEL_ZROTATION);
    ck_assert_int_eq(j[0].has_end_site, 0);
    ck_assert_str_eq(j[1].name, "chest");
    ck_assert_int_eq(j[1].parent, 0);
    ck_assert_int_eq(j[1].first_channel, 6);
    ck_assert_int_eq(j[1].has_end_site, 1);
    ck_assert(j[1].end_site[1] == 5.0 && j[1].offset[1] == 10.0);
    ck_assert_str_eq(j[2].name, "leg");
    ck_assert_int_eq(j[2].parent, 0);
    ck_assert_int_eq(j[2].first_channel, 9);
    ck_assert_int_eq(j[2].channels[1], SW_CHANNEL_YROTATION);
    ck_assert(j[2].offset[0] == 1.5 && j[2].offset[1] == -20.0 && j[2].offset[2] == 0.25);
    for (int i = 0; i < 11; i++) {
        ck_assert(bvh.values[i] == i + 1);
        ck_assert(bvh.values[11 + i] == -(i + 1));
    }
    sw_rotation_order order;
    ck_assert(sw_joint_rotation_order(&j[0], &order) && order == SW_ORDER_ZYX);
    ck_assert(sw_joint_rotation_order(&j[1], &order) && order == SW_ORDER_ZXY);
    ck_assert(!sw_joint_rotation_order(&j[2], &order));
    sw_bvh_free(&bvh);
    sw_bvh_free(&bvh); /* a freed object is fine */
}
END_TEST

START_TEST(test_rotation_orders) {
    static const char *const axes = "XYZ";
    for (int o = 0; o < SW_ORDER_COUNT_; o++) {
        int a[3];
        ck_assert_int_eq(sw_rotation_order_axes((sw_rotation_order)o, a), SW_OK);
        char text[1024];
        snprintf(text, sizeof text,
                 "HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition "
                 "%crotation %crotation %crotation\nJOINT j\n{\nOFFSET 1 2 3\nCHANNELS 3 %crotation "
                 "%crotation %crotation\n}\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n"
                 "0 1 2 10 11 12 20 21 22\n",
                 axes[a[0]], axes[a[1]], axes[a[2]], axes[a[0]], axes[a[1]], axes[a[2]]);
        sw_bvh bvh;
        sw_error err;
        ck_assert_msg(read_text(text, NULL, &bvh, &err) == SW_OK, "%s", err.message);
        for (int k = 0; k < 2; k++) {
            sw_rotation_order got;
            ck_assert(sw_joint_rotation_order(&bvh.skeleton.joints[k], &got));
            ck_assert_int_eq(got, o);
        }
        ck_assert_int_eq(bvh.skeleton.joints[1].channels[0], SW_CHANNEL_XROTATION + a[0]);
        ck_assert(bvh.values[6] == 20.0 && bvh.values[8] == 22.0);
        sw_bvh_free(&bvh);
    }
}
END_TEST

/* Joints with 0, 1, ... 6 channels in a chain, each in a different order. */
START_TEST(test_channel_counts) {
    static const char *const layouts[7] = {
        "0",
        "1 Yrotation",
        "2 Zposition Xrotation",
        "3 Yrotation Xposition Zrotation",
        "4 Xrotation Yrotation Zrotation Yposition",
        "5 Zrotation Zposition Yrotation Yposition Xrotation",
        "6 Zrotation Xrotation Yrotation Xposition Yposition Zposition",
    };
    text_buf t = {0};
    tb_add(&t, "HIERARCHY\n");
    for (int k = 0; k < 7; k++) {
        char line[160];
        snprintf(line, sizeof line, "%s j%d\n{\nOFFSET %d 0 0\nCHANNELS %s\n", k ? "JOINT" : "ROOT", k, k,
                 layouts[k]);
        tb_add(&t, line);
    }
    tb_add(&t, "End Site\n{\nOFFSET 0 0 1\n}\n");
    for (int k = 0; k < 7; k++) tb_add(&t, "}\n");
    tb_add(&t, "MOTION\nFrames: 1\nFrame Time: 0.04\n");
    for (int v = 0; v < 21; v++) {
        char num[16];
        snprintf(num, sizeof num, "%d ", v);
        tb_add(&t, num);
    }
    tb_add(&t, "\n");
    sw_bvh bvh;
    sw_error err;
    ck_assert_msg(read_text(t.s, NULL, &bvh, &err) == SW_OK, "%d: %s", err.line, err.message);
    ck_assert_int_eq(bvh.skeleton.joint_count, 7);
    ck_assert_int_eq(bvh.skeleton.channel_count, 21);
    int first = 0;
    for (int k = 0; k < 7; k++) {
        const sw_joint *j = &bvh.skeleton.joints[k];
        ck_assert_int_eq(j->channel_count, k);
        ck_assert_int_eq(j->first_channel, first);
        ck_assert_int_eq(j->parent, k - 1);
        ck_assert(j->offset[0] == k);
        first += k;
    }
    ck_assert_int_eq(bvh.skeleton.joints[5].channels[4], SW_CHANNEL_XROTATION);
    ck_assert_int_eq(bvh.skeleton.joints[6].channels[5], SW_CHANNEL_ZPOSITION);
    ck_assert(bvh.skeleton.joints[6].has_end_site);
    for (int v = 0; v < 21; v++) ck_assert(bvh.values[v] == v);
    sw_bvh_free(&bvh);
    free(t.s);
}
END_TEST

/* LF, CRLF and bare CR in one buffer; the error line counts each as one break. */
START_TEST(test_mixed_line_endings) {
    static const char *const breaks[3] = {"\n", "\r\n", "\r"};
    text_buf t = {0};
    const char *s = small_bvh;
    int line = 0;
    while (*s) {
        const char *nl = strchr(s, '\n');
        char piece[256];
        snprintf(piece, sizeof piece, "%.*s%s", (int)(nl - s), s, breaks[line % 3]);
        tb_add(&t, piece);
        s = nl + 1;
        line++;
    }
    sw_bvh bvh;
    sw_error err;
    ck_assert_msg(read_text(t.s, NULL, &bvh, &err) == SW_OK, "%d: %s", err.line, err.message);
    ck_assert_int_eq(bvh.frame_count, 2);
    ck_assert(bvh.values[21] == -11.0);
    sw_bvh_free(&bvh);
    /* Break frame 2 (line 25): the position must say line 25. */
    char *minus = strstr(t.s, "-6");
    minus[1] = 'x';
    ck_assert_int_eq(read_text(t.s, NULL, &bvh, &err), SW_ERROR_BAD_NUMBER);
    ck_assert_int_eq(err.line, 25);
    ck_assert_int_eq(err.column, 16); /* the token "-x" starts at byte 16 of the line */
    free(t.s);
}
END_TEST

/* Exponents, signs, leading dots and the like equal strtod bit for bit. */
START_TEST(test_number_forms) {
    static const char *const nums[] = {
        "1e3",
        "-2.5E-3",
        "+4e+2",
        ".5",
        "5.",
        "-.5e1",
        "1E0",
        "0.000001e6",
        "-0",
        "-0.0e5",
        "0e-400",
        "1e-320",
        "4.9406564584124654e-324",
        "2.2250738585072011e-308",
        "1.7976931348623157e308",
        "0.1",
        "0.30000000000000004",
        "123456789012345678901234567890",
        "9007199254740993",
        "9007199254740992",
        "1.00000000000000011102230246251565404236316680908203125",
        "000000000000000000000000001.5",
        "3.141592653589793238462643383279",
        "1e22",
        "1e23",
        "-6.25833e-11",
        "12345678901234567890e-30",
        "1.5e+0000000000000000000000002",
        "0.000000000000000000000000000000000000000000123",
    };
    int count = (int)(sizeof nums / sizeof nums[0]);
    text_buf t = {0};
    tb_add(&t, "HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\nCHANNELS 1 Xposition\n}\nMOTION\nFrames: ");
    char num[32];
    snprintf(num, sizeof num, "%d\nFrame Time: 8.33333e-3\n", count);
    tb_add(&t, num);
    for (int i = 0; i < count; i++) {
        tb_add(&t, nums[i]);
        tb_add(&t, "\n");
    }
    sw_bvh bvh;
    sw_error err;
    ck_assert_msg(read_text(t.s, NULL, &bvh, &err) == SW_OK, "%d: %s", err.line, err.message);
    for (int i = 0; i < count; i++) {
        double want = strtod(nums[i], NULL);
        ck_assert_msg(memcmp(&want, &bvh.values[i], sizeof want) == 0, "%s: %.17g != %.17g", nums[i],
                      bvh.values[i], want);
    }
    ck_assert(signbit(bvh.values[8]) && signbit(bvh.values[9]));
    ck_assert(bvh.frame_time == strtod("8.33333e-3", NULL));
    sw_bvh_free(&bvh);
    free(t.s);
}
END_TEST

#if defined(SW_TEST_MALLOC_WRAP)
/* A number of 4093 bytes takes the strtod path through a heap copy (the stack buffer holds
 * 511 bytes and a NUL). When that copy cannot be allocated, the parser and the reader say out
 * of memory, at the number, instead of calling a well-formed number a syntax error; with the
 * allocation back the same text reads to strtod's value. */
START_TEST(test_long_number_out_of_memory) {
    enum { LEN = 4093 };
    char *num = malloc(LEN + 1);
    ck_assert_ptr_nonnull(num);
    num[0] = '1';
    num[1] = '.';
    memset(num + 2, '3', LEN - 2);
    num[LEN] = '\0';
    double want = strtod(num, NULL), v = 0.0;
    const char *end = NULL;
    sw_test_fail_malloc(LEN + 1);
    ck_assert_int_eq(sw__number_parse(num, &end, &v), SW__NUMBER_OUT_OF_MEMORY);
    ck_assert_int_eq(sw_test_malloc_failures(), 1);
    ck_assert_ptr_eq(end, num + LEN);
    sw_test_fail_malloc(0);
    ck_assert_int_eq(sw__number_parse(num, &end, &v), SW__NUMBER_OK);
    ck_assert(memcmp(&v, &want, sizeof v) == 0);

    /* through the reader: the number as a frame value (line 10), then as an OFFSET (line 4) */
    for (int in_offset = 0; in_offset < 2; in_offset++) {
        text_buf t = {0};
        tb_add(&t, "HIERARCHY\nROOT r\n{\nOFFSET ");
        tb_add(&t, in_offset ? num : "0");
        tb_add(&t, " 0 0\nCHANNELS 1 Xposition\n}\nMOTION\nFrames: 1\nFrame Time: 0.01\n");
        tb_add(&t, in_offset ? "0" : num);
        tb_add(&t, "\n");
        sw_bvh bvh;
        sw_error err;
        sw_test_fail_malloc(LEN + 1);
        ck_assert_int_eq(read_text(t.s, NULL, &bvh, &err), SW_ERROR_OUT_OF_MEMORY);
        ck_assert_int_eq(sw_test_malloc_failures(), 1);
        ck_assert(is_zeroed(&bvh));
        ck_assert_int_eq(err.result, SW_ERROR_OUT_OF_MEMORY);
        ck_assert_int_eq(err.line, in_offset ? 4 : 10);
        ck_assert_int_eq(err.column, in_offset ? 8 : 1);
        ck_assert_msg(strstr(err.message, "out of memory reading the 4093-byte number '1.333"), "%s", err.message);
        sw_test_fail_malloc(0);
        ck_assert_msg(read_text(t.s, NULL, &bvh, &err) == SW_OK, "%s", err.message);
        double got = in_offset ? bvh.skeleton.joints[0].offset[0] : bvh.values[0];
        ck_assert(memcmp(&got, &want, sizeof got) == 0);
        sw_bvh_free(&bvh);
        free(t.s);
    }
    free(num);
}
END_TEST
#endif

/* A deterministic generator for the random-number test. */
static uint64_t rng_next(uint64_t *s) {
    *s ^= *s << 13;
    *s ^= *s >> 7;
    *s ^= *s << 17;
    return *s;
}

/* 60000 random decimal tokens (1 to 25 digits, any point, exponents across the whole double
 * range) compared with strtod bit for bit: covers the fast path and the fallback. */
START_TEST(test_numbers_random_exact) {
    enum { COUNT = 60000 };
    text_buf t = {0};
    char line[256];
    snprintf(line, sizeof line,
             "HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition "
             "Xrotation Yrotation Zrotation\n}\nMOTION\nFrames: %d\nFrame Time: 1\n",
             COUNT / 6);
    tb_add(&t, line);
    char(*tokens)[64] = malloc(COUNT * sizeof *tokens);
    uint64_t s = 0x9e3779b97f4a7c15u;
    for (int i = 0; i < COUNT; i++) {
        char *p = tokens[i];
        uint64_t r = rng_next(&s);
        if (r & 1) *p++ = '-';
        int digits = 1 + (int)(rng_next(&s) % 25);
        int point = (int)(rng_next(&s) % (unsigned)(digits + 2)) - 1; /* -1: no point */
        for (int d = 0; d < digits; d++) {
            if (d == point) *p++ = '.';
            *p++ = (char)('0' + rng_next(&s) % 10);
        }
        if ((r >> 1) & 1) {
            int e = (int)(rng_next(&s) % 660) - 340;
            if (r & 4) e = (int)(rng_next(&s) % 50) - 25; /* often near the fast-path edge */
            p += sprintf(p, "e%d", e);
        }
        *p = '\0';
        double v = strtod(tokens[i], NULL);
        if (!isfinite(v)) strcpy(tokens[i], "1.5"); /* overflow is tested elsewhere */
        tb_add(&t, tokens[i]);
        tb_add(&t, i % 6 == 5 ? "\n" : " ");
    }
    sw_bvh bvh;
    sw_error err;
    ck_assert_msg(read_text(t.s, NULL, &bvh, &err) == SW_OK, "%d: %s", err.line, err.message);
    for (int i = 0; i < COUNT; i++) {
        double want = strtod(tokens[i], NULL);
        ck_assert_msg(memcmp(&want, &bvh.values[i], sizeof want) == 0, "%s: %.17g != %.17g", tokens[i],
                      bvh.values[i], want);
    }
    sw_bvh_free(&bvh);
    free(tokens);
    free(t.s);
}
END_TEST

/* Writes the decimal m x 10^scale into buf in one of three spellings picked by form: plain
 * digits with a point placed so the scale is (partly) taken by it, an exponent, or both. */
static void spell_decimal(uint64_t m, int scale, unsigned form, int negative, char *buf, size_t size) {
    char digits[24];
    int n = snprintf(digits, sizeof digits, "%llu", (unsigned long long)m);
    const char *sign = negative ? "-" : "";
    if (form % 3 == 0 || scale > 0) { /* exponent only */
        snprintf(buf, size, "%s%se%d", sign, digits, scale);
    } else if (form % 3 == 1 && -scale < n) { /* a point, no exponent */
        snprintf(buf, size, "%s%.*s.%s", sign, n + scale, digits, digits + n + scale);
    } else { /* "0.<digits>e<rest>": the point takes n digits, the exponent the rest */
        snprintf(buf, size, "%s0.%se%d", sign, digits, scale + n);
    }
}

/* The parser's exact paths against strtod, bit for bit, where they are hardest: mantissas of
 * 1 to 19 digits with scales -27..27 (Clinger's fast path inside |scale| <= 22 and m <= 2^53,
 * the 128-bit path around it), decimals exactly halfway between two doubles (m > 2^53,
 * scale -3..0: the ties-to-even rule), and multiples of 5^s that divide exactly. Each token
 * through sw__number_parse and sw__number_parse_inline. */
START_TEST(test_numbers_wide_exact) {
    uint64_t s = 0x2545f4914f6cdd1du;
    char token[64];
    int checked = 0;
    for (int i = 0; i < 150000; i++) {
        uint64_t m;
        int scale;
        unsigned kind = (unsigned)(rng_next(&s) % 4);
        if (kind == 0) { /* a tie: (2a + 1) 2^-e with a a 53-bit mantissa, written as (2a + 1) 5^e x 10^-e */
            uint64_t a = ((uint64_t)1 << 52) | (rng_next(&s) >> 12);
            int e = (int)(rng_next(&s) % 4);
            uint64_t odd = 2 * a + 1, p5 = 1;
            for (int k = 0; k < e; k++) p5 *= 5;
            int shift = (int)(rng_next(&s) % 2); /* also (2a + 1) 2, an exact double */
            m = (odd << shift) * p5;             /* < 2^55 x 125 < 2^62 */
            scale = -e;
        } else if (kind == 1) { /* a multiple of 5^s over 10^s: exact in binary */
            int e = 1 + (int)(rng_next(&s) % 27);
            uint64_t p5 = 1;
            for (int k = 0; k < e; k++) p5 *= 5;
            uint64_t limit = UINT64_MAX / p5;
            m = p5 * (1 + rng_next(&s) % (limit < 100000 ? limit : 100000));
            scale = -e;
        } else { /* any mantissa of 1 to 19 digits */
            int digits = 1 + (int)(rng_next(&s) % 19);
            m = 0;
            for (int d = 0; d < digits; d++) m = m * 10 + rng_next(&s) % 10;
            if (m == 0) m = 7;
            scale = (int)(rng_next(&s) % 55) - 27;
        }
        spell_decimal(m, scale, (unsigned)rng_next(&s), (int)(rng_next(&s) & 1), token, sizeof token);
        double want = strtod(token, NULL), got = 0.0, got_inline = 0.0;
        const char *end = NULL, *end_inline = NULL;
        ck_assert_int_eq(sw__number_parse(token, &end, &got), SW__NUMBER_OK);
        ck_assert_int_eq(sw__number_parse_inline(token, &end_inline, &got_inline), SW__NUMBER_OK);
        ck_assert_msg(memcmp(&want, &got, sizeof want) == 0, "%s: %.17g != strtod's %.17g", token, got, want);
        ck_assert_msg(memcmp(&want, &got_inline, sizeof want) == 0, "%s (inline): %.17g != strtod's %.17g", token,
                      got_inline, want);
        ck_assert(end == token + strlen(token) && end_inline == end);
        checked++;
    }
    ck_assert_int_eq(checked, 150000);
}
END_TEST

START_TEST(test_keywords_any_case_and_names) {
    const char *text =
        "\xEF\xBB\xBFhierarchy\r\nroot mixamorig:Hips\r\n{\r\n  offset 0 0 0\r\n"
        "  channels 3 xPOSITION yposition ZPosition\r\n  joint mixamorig:Spine.001\r\n  {\r\n"
        "    Offset 0 1 0\r\n    Channels 0\r\n    END SITE\r\n    {\r\n      OFFSET 0 1 0\r\n    }\r\n"
        "  }\r\n  JOINT \xC3\xA9paule_(L)\r\n  {\r\n    OFFSET 1 0 0\r\n    CHANNELS 1 Zrotation\r\n  }\r\n"
        "}\r\nmotion\r\nFRAMES: 2\r\nframe time: 0.5\r\n1 2 3 4   \r\n\r\n  \t\r\n5 6 7 8\t\r\n\r\n\n \n";
    sw_bvh bvh;
    sw_error err;
    ck_assert_msg(read_text(text, NULL, &bvh, &err) == SW_OK, "%d: %s", err.line, err.message);
    ck_assert_int_eq(bvh.skeleton.joint_count, 3);
    ck_assert_int_eq(sw_skeleton_find_joint(&bvh.skeleton, "mixamorig:Hips"), 0);
    ck_assert_int_eq(sw_skeleton_find_joint(&bvh.skeleton, "mixamorig:Spine.001"), 1);
    ck_assert_int_eq(sw_skeleton_find_joint(&bvh.skeleton, "\xC3\xA9paule_(L)"), 2);
    ck_assert_int_eq(bvh.skeleton.joints[1].channel_count, 0);
    ck_assert_int_eq(bvh.skeleton.joints[0].channels[2], SW_CHANNEL_ZPOSITION);
    ck_assert_int_eq(bvh.frame_count, 2);
    ck_assert(bvh.values[7] == 8.0);
    sw_bvh_free(&bvh);

    /* "Frames :" and "Frame Time :" with a space before the colon, no final line break. */
    const char *spaced = "HIERARCHY ROOT a { OFFSET 0 0 0 CHANNELS 1 Xposition } MOTION Frames : 1\n"
                         "Frame Time : 1\n42";
    ck_assert_msg(read_text(spaced, NULL, &bvh, &err) == SW_OK, "%d: %s", err.line, err.message);
    ck_assert(bvh.values[0] == 42.0);
    sw_bvh_free(&bvh);
}
END_TEST

START_TEST(test_no_channels_and_no_frames) {
    const char *text = "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 0\n}\nMOTION\nFrames: 3\n"
                       "Frame Time: 0.1\n\n\n\n";
    sw_bvh bvh;
    sw_error err;
    ck_assert_msg(read_text(text, NULL, &bvh, &err) == SW_OK, "%s", err.message);
    ck_assert_int_eq(bvh.skeleton.channel_count, 0);
    ck_assert_int_eq(bvh.frame_count, 3);
    sw_bvh_free(&bvh);
    const char *none = "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 2 Xrotation Yrotation\n}\nMOTION\n"
                       "Frames: 0\nFrame Time: 0.1\n";
    ck_assert_msg(read_text(none, NULL, &bvh, &err) == SW_OK, "%s", err.message);
    ck_assert_int_eq(bvh.frame_count, 0);
    ck_assert_int_eq(bvh.skeleton.channel_count, 2);
    sw_bvh_free(&bvh);
}
END_TEST

/* ---- caps on big inputs built in memory ------------------------------------------------ */

/* n joints nested each in the previous one (a chain n deep). */
static char *deep_chain(int n) {
    text_buf t = {0};
    tb_add(&t, "HIERARCHY\n");
    for (int k = 0; k < n; k++)
        tb_add(&t, k ? "JOINT j{}\n{ OFFSET 0 1 0 CHANNELS 0\n"
                     : "ROOT r\n{ OFFSET 0 0 0 CHANNELS 1 Xrotation\n");
    for (int k = 0; k < n; k++) tb_add(&t, "}\n");
    tb_add(&t, "MOTION\nFrames: 1\nFrame Time: 0.1\n7\n");
    /* unique names: replace each "j{}" by a number */
    char *out = malloc(t.n + (size_t)n * 8 + 1);
    char *o = out;
    int id = 0;
    for (const char *s = t.s; *s; s++) {
        if (s[0] == 'j' && s[1] == '{' && s[2] == '}') {
            o += sprintf(o, "j%d", id++);
            s += 2;
        } else {
            *o++ = *s;
        }
    }
    *o = '\0';
    free(t.s);
    return out;
}

START_TEST(test_joint_cap_and_depth) {
    sw_bvh bvh;
    sw_error err;
    char *ok = deep_chain(SW_BVH_MAX_JOINTS);
    ck_assert_msg(read_text(ok, NULL, &bvh, &err) == SW_OK, "%d: %s", err.line, err.message);
    ck_assert_int_eq(bvh.skeleton.joint_count, SW_BVH_MAX_JOINTS);
    ck_assert_int_eq(bvh.skeleton.joints[SW_BVH_MAX_JOINTS - 1].parent, SW_BVH_MAX_JOINTS - 2);
    sw_bvh_free(&bvh);
    free(ok);
    /* One more joint, and a chain 200000 deep: a cap error, never a stack overflow. */
    int sizes[2] = {SW_BVH_MAX_JOINTS + 1, 200000};
    for (int i = 0; i < 2; i++) {
        char *bad = deep_chain(sizes[i]);
        ck_assert_int_eq(read_text(bad, NULL, &bvh, &err), SW_ERROR_LIMIT_EXCEEDED);
        ck_assert_int_eq(err.line, 2 + 2 * SW_BVH_MAX_JOINTS); /* two lines per joint */
        ck_assert_ptr_nonnull(strstr(err.message, "more than 1024 joints"));
        ck_assert(is_zeroed(&bvh));
        free(bad);
    }
}
END_TEST

/* 22 joints x 6 channels = 132 channels, with `frames` declared and one frame line. */
static char *wide_file(long long frames) {
    text_buf t = {0};
    tb_add(&t, "HIERARCHY\nROOT j0\n{\nOFFSET 0 0 0\n"
               "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n");
    for (int k = 1; k < 22; k++) {
        char line[128];
        snprintf(line, sizeof line,
                 "JOINT j%d\n{\nOFFSET 0 1 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation "
                 "Xrotation Yrotation\n}\n",
                 k);
        tb_add(&t, line);
    }
    char line[96];
    snprintf(line, sizeof line, "}\nMOTION\nFrames: %lld\nFrame Time: 0.01\n", frames);
    tb_add(&t, line);
    for (int c = 0; c < 132; c++) tb_add(&t, "1 ");
    tb_add(&t, "\n");
    return t.s;
}

START_TEST(test_value_caps) {
    sw_bvh bvh;
    sw_error err;
    /* 2e6 frames x 132 channels > SW_BVH_MAX_VALUES: refused before any allocation. */
    char *text = wide_file(2000000);
    ck_assert_int_eq(read_text(text, NULL, &bvh, &err), SW_ERROR_LIMIT_EXCEEDED);
    ck_assert_ptr_nonnull(strstr(err.message, "2000000 frames x 132 channels"));
    free(text);
    /* 1e6 frames x 132 channels is within the caps (1 GiB of doubles) but the text holds one
     * frame: the reader sizes its buffer by the text, so this neither allocates 1 GiB nor
     * fails for memory; it is a plain frame mismatch, or 1 frame when missing frames are ok. */
    text = wide_file(1000000);
    ck_assert_int_eq(read_text(text, NULL, &bvh, &err), SW_ERROR_FRAME_MISMATCH);
    ck_assert_ptr_nonnull(strstr(err.message, "ends after 1 frame lines, 'Frames:' declares 1000000"));
    sw_bvh_read_options opt = {0};
    opt.allow_missing_frames = 1;
    ck_assert_int_eq(read_text(text, &opt, &bvh, &err), SW_OK);
    ck_assert_int_eq(bvh.frame_count, 1);
    sw_bvh_free(&bvh);
    free(text);
}
END_TEST

START_TEST(test_size_cap_and_arguments) {
    sw_bvh bvh;
    sw_error err;
    sw_bvh_read_options opt = {0};
    opt.max_file_size = 100;
    ck_assert_int_eq(read_text(small_bvh, &opt, &bvh, &err), SW_ERROR_FILE_TOO_LARGE);
    ck_assert_ptr_nonnull(strstr(err.message, "cap of 100 bytes"));
    ck_assert(is_zeroed(&bvh));
    char path[1024];
    snprintf(path, sizeof path, "%s/bad/frame_too_many_numbers.bvh", SW_TEST_DATA_DIR);
    ck_assert_int_eq(sw_bvh_read_file(path, &opt, &bvh, &err), SW_ERROR_FILE_TOO_LARGE);
    opt.max_file_size = sizeof small_bvh - 1; /* exactly the size: fine */
    ck_assert_int_eq(read_text(small_bvh, &opt, &bvh, &err), SW_OK);
    sw_bvh_free(&bvh);

    ck_assert_int_eq(sw_bvh_read_file("/nonexistent/walk.bvh", NULL, &bvh, &err), SW_ERROR_IO);
    ck_assert_str_eq(err.file, "/nonexistent/walk.bvh");
    ck_assert(is_zeroed(&bvh));
    ck_assert_int_eq(sw_bvh_read_file(SW_TEST_DATA_DIR, NULL, &bvh, &err), SW_ERROR_IO);
    ck_assert_int_eq(sw_bvh_read_memory(NULL, 10, NULL, NULL, &bvh, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_bvh_read_memory(small_bvh, 10, NULL, NULL, NULL, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_bvh_read_file(NULL, NULL, &bvh, NULL), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_bvh_read_memory(NULL, 0, NULL, NULL, &bvh, NULL), SW_ERROR_EMPTY_INPUT);
    /* err is optional */
    ck_assert_int_eq(read_text("HIERARCHY ROOT", NULL, &bvh, NULL), SW_ERROR_SYNTAX);
}
END_TEST

/* ---- fuzz-ish: every truncation and many byte changes must fail cleanly or succeed ---- */

static void check_outcome(const char *data, size_t n) {
    char *exact = malloc(n ? n : 1); /* no slack after the bytes: ASan sees over-reads */
    if (n) memcpy(exact, data, n);
    sw_bvh bvh;
    sw_error err;
    sw_result r = sw_bvh_read_memory(exact, n, "fuzz", NULL, &bvh, &err);
    free(exact);
    if (r == SW_OK) {
        ck_assert_int_ge(bvh.skeleton.joint_count, 1);
        ck_assert_ptr_nonnull(bvh.values);
        ck_assert_int_eq(bvh.skeleton.joints[0].parent, -1);
        sw_bvh_free(&bvh);
        return;
    }
    /* a failure with a code the library names (not "SW_ERROR_UNKNOWN") */
    ck_assert(r != SW_OK && strncmp(sw_result_string(r), "SW_ERROR_UNKNOWN", 16) != 0);
    ck_assert_int_eq(err.result, r);
    ck_assert(err.message[0] != '\0');
    ck_assert_int_ge(err.line, 0);
    ck_assert(is_zeroed(&bvh));
}

START_TEST(test_fuzz_truncate_and_flip) {
    size_t n = sizeof small_bvh - 1;
    for (size_t cut = 0; cut <= n; cut++) check_outcome(small_bvh, cut);
    static const char subst[] = {'\0', ' ', '\n', '\r',   '{',    '}',        '9', '.',
                                 '-',  'e', 'x',  '\x01', '\x7f', (char)0xff, ':'};
    char *copy = malloc(n);
    for (size_t i = 0; i < n; i++) {
        for (size_t k = 0; k < sizeof subst; k++) {
            memcpy(copy, small_bvh, n);
            copy[i] = subst[k];
            check_outcome(copy, n);
            check_outcome(copy, i + 1); /* the change as the last byte */
        }
    }
    /* Random multi-byte damage. */
    uint64_t s = 12345;
    for (int round = 0; round < 20000; round++) {
        memcpy(copy, small_bvh, n);
        int flips = 1 + (int)(rng_next(&s) % 4);
        for (int f = 0; f < flips; f++) copy[rng_next(&s) % n] ^= (char)(1 << (rng_next(&s) % 8));
        check_outcome(copy, n - rng_next(&s) % 8);
    }
    free(copy);
}
END_TEST

Suite *sw_bvh_suite(void) {
    Suite *s = suite_create("bvh");
    TCase *bad = tcase_create("bad_fixtures");
    tcase_add_test(bad, test_every_fixture_has_a_row);
    tcase_add_loop_test(bad, test_bad_fixture, 0, sw_test_bad_bvh_count);
    tcase_add_loop_test(bad, test_bad_fixture_memory, 0, sw_test_bad_bvh_count);
    tcase_add_test(bad, test_allow_missing_frames);
    suite_add_tcase(s, bad);
    TCase *good = tcase_create("good_paths");
    tcase_add_test(good, test_small_file);
    tcase_add_test(good, test_rotation_orders);
    tcase_add_test(good, test_channel_counts);
    tcase_add_test(good, test_mixed_line_endings);
    tcase_add_test(good, test_number_forms);
    tcase_add_test(good, test_numbers_random_exact);
    tcase_add_test(good, test_numbers_wide_exact);
    tcase_add_test(good, test_keywords_any_case_and_names);
    tcase_add_test(good, test_no_channels_and_no_frames);
    suite_add_tcase(s, good);
    TCase *caps = tcase_create("caps");
    tcase_add_test(caps, test_joint_cap_and_depth);
    tcase_add_test(caps, test_value_caps);
    tcase_add_test(caps, test_size_cap_and_arguments);
#if defined(SW_TEST_MALLOC_WRAP)
    tcase_add_test(caps, test_long_number_out_of_memory);
#endif
    suite_add_tcase(s, caps);
    TCase *fuzz = tcase_create("fuzz");
    tcase_add_test(fuzz, test_fuzz_truncate_and_flip);
    suite_add_tcase(s, fuzz);
    return s;
}
