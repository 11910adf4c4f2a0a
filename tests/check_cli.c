/* The slopewalk tool as a user runs it: exit statuses and messages. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bvh_bad_cases.h"
#include "test_util.h"

Suite *sw_cli_suite(void);

static char out[1 << 16];

START_TEST(usage_and_help) {
    ck_assert_int_eq(sw_test_run_cli("--help", out, sizeof out), 0);
    ck_assert_ptr_nonnull(strstr(out, "info"));
    ck_assert_int_eq(sw_test_run_cli("", out, sizeof out), 2);
    ck_assert_int_eq(sw_test_run_cli("frobnicate", out, sizeof out), 2);
    ck_assert_ptr_nonnull(strstr(out, "unknown command 'frobnicate'"));
    ck_assert_int_eq(sw_test_run_cli("info", out, sizeof out), 2);
    ck_assert_int_eq(sw_test_run_cli("info --bogus x.bvh", out, sizeof out), 2);
    ck_assert_int_eq(sw_test_run_cli("gen --help", out, sizeof out), 0);
    ck_assert_ptr_nonnull(strstr(out, "--extra-people"));
    ck_assert_int_eq(sw_test_run_cli("--version", out, sizeof out), 0);
}
END_TEST

/* Bad command-line values are usage errors (2) that name the option. */
static const struct {
    const char *args, *says;
} bad_args[] = {
    {"gen -o /tmp/x --people 0", "--people"},
    {"gen -o /tmp/x --people 7x", "--people"},
    {"gen -o /tmp/x --slopes 5,abc", "--slopes"},
    {"gen -o /tmp/x --slopes 5,,10", "--slopes"},
    {"gen -o /tmp/x --slopes 45", "--slopes"},
    {"gen -o /tmp/x --fps -1", "--fps"},
    {"gen -o /tmp/x --fps nan", "--fps"},
    {"gen -o /tmp/x --duration 1e999", "--duration"},
    {"gen -o /tmp/x --seed -3", "--seed"},
    {"gen -o /tmp/x --seed", "--seed"},
    {"gen --people 2", "-o DIR"},
};

START_TEST(bad_arguments_are_usage_errors) {
    ck_assert_int_eq(sw_test_run_cli(bad_args[_i].args, out, sizeof out), 2);
    ck_assert_msg(strstr(out, bad_args[_i].says), "'%s' printed: %s", bad_args[_i].args, out);
}
END_TEST

/* Every malformed fixture (bvh_bad_cases.c, which check_bvh holds to the directory's files):
 * status 1, and the message starts with "FILE:LINE:COLUMN: " at the row's line (with "FILE: "
 * alone where the input has no content) and holds the row's phrase. */
START_TEST(malformed_files_exit_1_with_file_and_line) {
    const sw_test_bad_bvh *c = &sw_test_bad_bvh_cases[_i];
    char path[1024], args[2048], prefix[1100];
    snprintf(path, sizeof path, "%s/bad/%s.bvh", SW_TEST_DATA_DIR, c->fixture);
    snprintf(args, sizeof args, "info '%s'", path);
    int status = sw_test_run_cli(args, out, sizeof out);
    ck_assert_msg(status == 1, "%s: status %d, printed: %s", c->fixture, status, out);
    if (c->line > 0) snprintf(prefix, sizeof prefix, "%s:%d:", path, c->line);
    else snprintf(prefix, sizeof prefix, "%s: ", path);
    ck_assert_msg(strncmp(out, prefix, strlen(prefix)) == 0, "%s: expected '%s...', printed: %s", c->fixture, prefix,
                  out);
    if (c->line > 0) { /* then the column, a number from 1, and ": " */
        char *end;
        long column = strtol(out + strlen(prefix), &end, 10);
        ck_assert_msg(column >= 1 && strncmp(end, ": ", 2) == 0, "%s: no column after the line: %s", c->fixture, out);
    }
    ck_assert_msg(strstr(out, c->phrase), "%s: '%s' is not in: %s", c->fixture, c->phrase, out);
}
END_TEST

START_TEST(missing_file_exits_1) {
    ck_assert_int_eq(sw_test_run_cli("info /nonexistent/walk.bvh", out, sizeof out), 1);
    ck_assert_ptr_nonnull(strstr(out, "/nonexistent/walk.bvh: cannot open the file"));
}
END_TEST

START_TEST(info_on_a_real_capture) {
    char path[1024];
    if (!sw_test_cmu_path("35_01", path, sizeof path)) {
        sw_test_skip("info on 35_01", "../shared/data/cmu is absent");
        return;
    }
    char args[1100];
    snprintf(args, sizeof args, "info '%s'", path);
    ck_assert_int_eq(sw_test_run_cli(args, out, sizeof out), 0);
    ck_assert_ptr_nonnull(strstr(out, "joints:     43\n"));
    ck_assert_ptr_nonnull(strstr(out, "channels:   132\n"));
    ck_assert_ptr_nonnull(strstr(out, "frames:     359\n"));
    ck_assert_ptr_nonnull(strstr(out, "frame time: 0.00833333 s"));
    ck_assert_ptr_nonnull(strstr(out, "duration:   2.9917 s"));          /* 359 x 0.00833333 */
    ck_assert_ptr_nonnull(strstr(out, "pos XYZ, rot ZYX"));              /* the root */
    ck_assert_ptr_nonnull(strstr(out, "rShin"));
}
END_TEST

START_TEST(gen_then_summary) {
    char dir[64], args[512];
    ck_assert_ptr_nonnull(sw_test_temp_dir(dir, sizeof dir));
    snprintf(args, sizeof args, "gen --quiet --people 2 --slopes 0,10 --duration 3 --contacts -o %s/set", dir);
    ck_assert_msg(sw_test_run_cli(args, out, sizeof out) == 0, "gen printed: %s", out);
    snprintf(args, sizeof args, "summary %s/set/manifest.tsv", dir);
    ck_assert_msg(sw_test_run_cli(args, out, sizeof out) == 0, "summary printed: %s", out);
    ck_assert_ptr_nonnull(strstr(out, "4 files (4 read, 0 failed), 2 subjects, 2 values of slope_deg"));
    /* 3 s at 120 fps, 21 joints and 66 channels on every line */
    ck_assert_ptr_nonnull(strstr(out, "      21       66        360     120"));
    ck_assert_int_eq(sw_test_remove_dir(dir), 0);
}
END_TEST

START_TEST(summary_reports_broken_manifest_line) {
    char dir[64], path[128], args[512];
    ck_assert_ptr_nonnull(sw_test_temp_dir(dir, sizeof dir));
    snprintf(path, sizeof path, "%s/manifest.tsv", dir);
    FILE *f = fopen(path, "w");
    ck_assert_ptr_nonnull(f);
    fputs("# a comment\nsubject\tslope_deg\tpath\np1\t0\ta.bvh\np1\tsteep\tb.bvh\n", f);
    fclose(f);
    snprintf(args, sizeof args, "summary %s", path);
    ck_assert_int_eq(sw_test_run_cli(args, out, sizeof out), 1);
    char expected[256];
    snprintf(expected, sizeof expected, "%s:4: the parameter value is not a finite number: steep", path);
    ck_assert_msg(strstr(out, expected), "printed: %s", out);
    ck_assert_int_eq(sw_test_remove_dir(dir), 0);
}
END_TEST

/* A model the loader refuses: inspect and synth say which section and field, not only the code. */
START_TEST(refused_model_names_section_and_field) {
    char dir[64], path[128], args[512];
    ck_assert_ptr_nonnull(sw_test_temp_dir(dir, sizeof dir));
    snprintf(path, sizeof path, "%s/m.swm", dir);
    FILE *in = fopen(SW_TEST_DATA_DIR "/model_v1.swm", "rb");
    ck_assert_ptr_nonnull(in);
    unsigned char bytes[4096];
    size_t n = fread(bytes, 1, sizeof bytes, in);
    fclose(in);
    ck_assert_uint_gt(n, 40);
    bytes[8] = 9; /* format_version */
    FILE *f = fopen(path, "wb");
    ck_assert_ptr_nonnull(f);
    ck_assert_uint_eq(fwrite(bytes, 1, n, f), n);
    fclose(f);
    char expected[256];
    snprintf(expected, sizeof expected, "%s: header, format_version: 9, newer than this library's %d (SW_ERROR_VERSION_TOO_NEW",
             path, SW_MODEL_FORMAT_VERSION);
    snprintf(args, sizeof args, "inspect %s", path);
    ck_assert_int_eq(sw_test_run_cli(args, out, sizeof out), 1);
    ck_assert_msg(strstr(out, expected), "printed: %s", out);
    snprintf(args, sizeof args, "synth %s %s/bad/empty.bvh --slope 5 -o %s/out.bvh", path, SW_TEST_DATA_DIR, dir);
    ck_assert_int_eq(sw_test_run_cli(args, out, sizeof out), 1);
    ck_assert_msg(strstr(out, expected), "printed: %s", out);
    ck_assert_int_eq(sw_test_remove_dir(dir), 0);
}
END_TEST

Suite *sw_cli_suite(void) {
    Suite *s = suite_create("cli");
    TCase *tc = tcase_create("cli");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, usage_and_help);
    tcase_add_loop_test(tc, bad_arguments_are_usage_errors, 0, (int)(sizeof bad_args / sizeof bad_args[0]));
    tcase_add_loop_test(tc, malformed_files_exit_1_with_file_and_line, 0, sw_test_bad_bvh_count);
    tcase_add_test(tc, missing_file_exits_1);
    tcase_add_test(tc, gen_then_summary);
    tcase_add_test(tc, summary_reports_broken_manifest_line);
    tcase_add_test(tc, refused_model_names_section_and_field);
    suite_add_tcase(s, tc);
    TCase *cmu = tcase_create("cmu");
    tcase_set_tags(cmu, SW_TEST_CMU_TAG);
    tcase_add_test(cmu, info_on_a_real_capture);
    suite_add_tcase(s, cmu);
    return s;
}
