/* Manifests: the good shapes and every kind of bad row. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "test_util.h"

Suite *sw_manifest_suite(void);

static void write_text(const char *path, const char *text, size_t n) {
    FILE *f = fopen(path, "wb");
    ck_assert_ptr_nonnull(f);
    ck_assert_uint_eq(fwrite(text, 1, n, f), n);
    fclose(f);
}

START_TEST(reads_rows_comments_crlf_and_parameter_name) {
    char dir[64], path[128];
    ck_assert_ptr_nonnull(sw_test_temp_dir(dir, sizeof dir));
    snprintf(path, sizeof path, "%s/m.tsv", dir);
    const char text[] = "# generated\r\nsubject\tmud_depth_cm\tpath\r\n\r\np1\t0\twalks/p1_0.bvh\r\n"
                        "# another comment\np1\t2.5e1\t/abs/p1_25.bvh\np2\t-3\tp2.bvh";
    write_text(path, text, sizeof text - 1);
    sw_manifest m;
    sw_error err;
    ck_assert_int_eq(sw_manifest_read(path, &m, &err), SW_OK);
    ck_assert_str_eq(m.parameter, "mud_depth_cm");
    ck_assert_int_eq(m.row_count, 3);
    ck_assert_str_eq(m.rows[0].subject, "p1");
    ck_assert_double_eq(m.rows[0].value, 0.0);
    char expected[160];
    snprintf(expected, sizeof expected, "%s/walks/p1_0.bvh", dir);
    ck_assert_str_eq(m.rows[0].path, expected);
    ck_assert_int_eq(m.rows[0].line, 4);
    ck_assert_double_eq(m.rows[1].value, 25.0);
    ck_assert_str_eq(m.rows[1].path, "/abs/p1_25.bvh"); /* absolute paths are kept */
    ck_assert_int_eq(m.rows[2].line, 7);
    ck_assert_double_eq(m.rows[2].value, -3.0);
    sw_manifest_free(&m);
    sw_manifest_free(&m); /* freeing twice is harmless */
    ck_assert_int_eq(sw_test_remove_dir(dir), 0);
}
END_TEST

static const struct {
    const char *name, *text;
    sw_result result;
    int line;
    const char *says;
} bad[] = {
    {"empty", "", SW_ERROR_EMPTY_INPUT, 0, "no header"},
    {"only comments", "# nothing\n\n", SW_ERROR_EMPTY_INPUT, 0, "no header"},
    {"header only", "subject\tslope_deg\tpath\n", SW_ERROR_EMPTY_INPUT, 0, "lists no files"},
    {"wrong header", "name\tslope\tfile\np1\t0\ta.bvh\n", SW_ERROR_SYNTAX, 1, "header"},
    {"spaces not tabs", "subject slope_deg path\n", SW_ERROR_SYNTAX, 1, "3 tab-separated"},
    {"two columns", "subject\tslope_deg\tpath\np1\t0\n", SW_ERROR_SYNTAX, 2, "found 2"},
    {"four columns", "subject\tslope_deg\tpath\np1\t0\ta\tb\n", SW_ERROR_SYNTAX, 2, "more than 3"},
    {"bad number", "subject\tslope_deg\tpath\np1\t5deg\ta.bvh\n", SW_ERROR_BAD_NUMBER, 2, "5deg"},
    {"nan", "subject\tslope_deg\tpath\np1\tnan\ta.bvh\n", SW_ERROR_BAD_NUMBER, 2, "nan"},
    {"overflow", "subject\tslope_deg\tpath\np1\t1e999\ta.bvh\n", SW_ERROR_BAD_NUMBER, 2, "1e999"},
    {"empty subject", "subject\tslope_deg\tpath\n\t0\ta.bvh\n", SW_ERROR_SYNTAX, 2, "subject"},
    {"empty path", "subject\tslope_deg\tpath\np1\t0\t\n", SW_ERROR_SYNTAX, 2, "path"},
    {"duplicate", "subject\tslope_deg\tpath\np1\t0\ta.bvh\np1\t0.0\tb.bvh\n", SW_ERROR_DUPLICATE_NAME, 3,
     "p1 at 0 (first on line 2)"},
    {"control byte", "subject\tslope_deg\tpath\np\0011\t0\ta.bvh\n", SW_ERROR_SYNTAX, 2, "text"},
    /* the first problem in file order is the one reported, whichever kind it is */
    {"duplicate before a bad line", "subject\tslope_deg\tpath\np1\t0\ta\np2\t5\tb\np1\t-0\tc\np3\tx\td\n",
     SW_ERROR_DUPLICATE_NAME, 4, "p1 at -0 (first on line 2)"},
    {"bad line before a duplicate", "subject\tslope_deg\tpath\np1\t0\ta\np3\tx\td\np1\t0\tc\n", SW_ERROR_BAD_NUMBER, 3,
     "x"},
    {"the earliest of two duplicates", "subject\tslope_deg\tpath\nb\t1\ta\na\t2\ta\na\t2\tb\nb\t1\tc\na\t2\td\n",
     SW_ERROR_DUPLICATE_NAME, 4, "a at 2 (first on line 3)"},
};

START_TEST(bad_manifests) {
    char dir[64], path[128];
    ck_assert_ptr_nonnull(sw_test_temp_dir(dir, sizeof dir));
    snprintf(path, sizeof path, "%s/m.tsv", dir);
    write_text(path, bad[_i].text, strlen(bad[_i].text));
    sw_manifest m;
    sw_error err;
    sw_result r = sw_manifest_read(path, &m, &err);
    ck_assert_msg(r == bad[_i].result, "%s: got %s", bad[_i].name, sw_result_string(r));
    ck_assert_int_eq(err.result, bad[_i].result);
    ck_assert_int_eq(err.line, bad[_i].line);
    ck_assert_str_eq(err.file, path);
    ck_assert_msg(strstr(err.message, bad[_i].says), "%s: message '%s'", bad[_i].name, err.message);
    ck_assert_int_eq(m.row_count, 0);
    ck_assert_ptr_null(m.rows);
    ck_assert_int_eq(sw_test_remove_dir(dir), 0);
}
END_TEST

START_TEST(nul_byte_and_missing_file) {
    char dir[64], path[128];
    ck_assert_ptr_nonnull(sw_test_temp_dir(dir, sizeof dir));
    snprintf(path, sizeof path, "%s/m.tsv", dir);
    write_text(path, "subject\tslope_deg\tpath\np1\t0\ta\0.bvh\n", 33);
    sw_manifest m;
    sw_error err;
    ck_assert_int_eq(sw_manifest_read(path, &m, &err), SW_ERROR_BINARY_DATA);
    remove(path);
    ck_assert_int_eq(sw_manifest_read(path, &m, &err), SW_ERROR_IO);
    ck_assert_ptr_nonnull(strstr(err.message, "cannot open"));
    ck_assert_int_eq(sw_test_remove_dir(dir), 0);
}
END_TEST

/* A manifest of rows subject i % 500 at value i / 500 (all distinct), after the header. */
static char *many_rows(int rows, size_t *size) {
    char *text = malloc((size_t)rows * 40 + 64);
    ck_assert_ptr_nonnull(text);
    size_t n = (size_t)sprintf(text, "subject\tslope_deg\tpath\n");
    for (int i = 0; i < rows; i++) n += (size_t)sprintf(text + n, "person%d\t%d\tp.bvh\n", i % 500, i / 500);
    *size = n;
    return text;
}

/* The caps: SW_MANIFEST_MAX_ROWS rows read (the duplicate check hashes, so this takes
 * milliseconds, not the minute a pairwise check took), one more refused naming the cap, a
 * duplicate found at the end; text over SW_MANIFEST_MAX_SIZE refused before it is read. */
START_TEST(row_cap_and_size_cap) {
    size_t size;
    char *text = many_rows(SW_MANIFEST_MAX_ROWS + 1, &size);
    sw_manifest m;
    sw_error err;
    ck_assert_int_eq(sw_manifest_read_memory(text, size, "big.tsv", &m, &err), SW_ERROR_LIMIT_EXCEEDED);
    ck_assert_int_eq(err.line, SW_MANIFEST_MAX_ROWS + 2);
    ck_assert_ptr_nonnull(strstr(err.message, "more than 100000 rows"));
    size_t cap_size = size - strlen("person0\t200\tp.bvh\n");
    ck_assert_int_eq(sw_manifest_read_memory(text, cap_size, "big.tsv", &m, &err), SW_OK);
    ck_assert_int_eq(m.row_count, SW_MANIFEST_MAX_ROWS);
    ck_assert_str_eq(m.rows[SW_MANIFEST_MAX_ROWS - 1].subject, "person499");
    ck_assert_double_eq(m.rows[SW_MANIFEST_MAX_ROWS - 1].value, 199.0);
    sw_manifest_free(&m);
    /* the last row repeats the first (person 0 at -0 is person 0 at 0) */
    char *dup = malloc(cap_size + 64);
    memcpy(dup, text, cap_size);
    size_t dup_size = cap_size + (size_t)sprintf(dup + cap_size, "person0\t-0\tq.bvh\n");
    ck_assert_int_eq(sw_manifest_read_memory(dup, dup_size, "big.tsv", &m, &err), SW_ERROR_DUPLICATE_NAME);
    ck_assert_int_eq(err.line, SW_MANIFEST_MAX_ROWS + 2);
    ck_assert_ptr_nonnull(strstr(err.message, "person0 at -0 (first on line 2)"));
    free(dup);
    free(text);
    /* a sparse file one byte over the cap: refused from its size, before it is read */
    char dir[64], path[128];
    ck_assert_ptr_nonnull(sw_test_temp_dir(dir, sizeof dir));
    snprintf(path, sizeof path, "%s/huge.tsv", dir);
    FILE *f = fopen(path, "wb");
    ck_assert_ptr_nonnull(f);
    ck_assert_int_eq(ftruncate(fileno(f), (off_t)SW_MANIFEST_MAX_SIZE + 1), 0);
    fclose(f);
    ck_assert_int_eq(sw_manifest_read(path, &m, &err), SW_ERROR_FILE_TOO_LARGE);
    ck_assert_ptr_nonnull(strstr(err.message, "more than the cap of 67108864 bytes"));
    ck_assert_int_eq(sw_test_remove_dir(dir), 0);
}
END_TEST

Suite *sw_manifest_suite(void) {
    Suite *s = suite_create("manifest");
    TCase *tc = tcase_create("manifest");
    tcase_add_test(tc, reads_rows_comments_crlf_and_parameter_name);
    tcase_add_loop_test(tc, bad_manifests, 0, (int)(sizeof bad / sizeof bad[0]));
    tcase_add_test(tc, nul_byte_and_missing_file);
    tcase_add_test(tc, row_cap_and_size_cap);
    suite_add_tcase(s, tc);
    return s;
}
