/* Manifests: the TSV that says which file is which person at which parameter value. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/manifest.h"
#include "io/error_internal.h"
#include "io/fs.h"

void sw_manifest_free(sw_manifest *manifest) {
    if (!manifest) return;
    for (int i = 0; i < manifest->row_count; i++) free(manifest->rows[i].path);
    free(manifest->rows);
    memset(manifest, 0, sizeof *manifest);
}

/* Splits a line (no line ending) at tabs into at most max fields; returns the field count
 * (max + 1 when there are more). */
static int split_tabs(char *line, char **fields, int max) {
    int n = 0;
    for (char *p = line;;) {
        if (n == max) return max + 1;
        fields[n++] = p;
        char *tab = strchr(p, '\t');
        if (!tab) return n;
        *tab = '\0';
        p = tab + 1;
    }
}

/* A path relative to the manifest is taken from the manifest's directory. */
static char *resolve(const char *manifest_path, const char *path) {
    const char *slash = strrchr(manifest_path, '/');
    size_t dir = (path[0] == '/' || !slash) ? 0 : (size_t)(slash - manifest_path + 1);
    size_t n = strlen(path);
    char *out = malloc(dir + n + 1);
    if (!out) return NULL;
    memcpy(out, manifest_path, dir);
    memcpy(out + dir, path, n + 1);
    return out;
}

static int text_ok(const char *s) {
    for (; *s; s++)
        if ((unsigned char)*s < 0x20) return 0;
    return 1;
}

/* Fills *err, then frees the file's text (detail may point into it) and the rows. */
static sw_result fail(sw_manifest *out, sw_error *err, sw_result r, const char *file, int line,
                      const char *what, const char *detail, char *data) {
    sw__error_set(err, r, file, line, 0, "%s%s", what, detail ? detail : "");
    free(data);
    sw_manifest_free(out);
    return r;
}

/* What went wrong on a line: the sentence and a detail copied out of the line. */
typedef struct line_error {
    const char *what;
    char detail[512];
} line_error;

/* The header line's three fields: subject<TAB>PARAMETER<TAB>path. */
static sw_result read_header(sw_manifest *out, char **f, line_error *e) {
    if (strcmp(f[0], "subject") != 0 || strcmp(f[2], "path") != 0 || !f[1][0] || strlen(f[1]) >= SW_NAME_MAX ||
        !text_ok(f[1])) {
        e->what = "the header must be subject<TAB>PARAMETER<TAB>path, e.g. subject\tslope_deg\tpath";
        return SW_ERROR_SYNTAX;
    }
    snprintf(out->parameter, sizeof out->parameter, "%s", f[1]);
    return SW_OK;
}

/* The repeat message for row `subject` at v against the earlier row `first`. */
static void repeat_message(const char *subject, double v, int first_line, line_error *e) {
    e->what = "a second row for ";
    snprintf(e->detail, sizeof e->detail, "%s at %g (first on line %d)", subject, v, first_line);
}

/* Whether subject at v repeats a row already read (one pass; for a row that is not appended). */
static int repeat_of(const sw_manifest *m, const char *subject, double v, line_error *e) {
    for (int i = 0; i < m->row_count; i++)
        if (strcmp(m->rows[i].subject, subject) == 0 && m->rows[i].value == v) {
            repeat_message(subject, v, m->rows[i].line, e);
            return 1;
        }
    return 0;
}

/* The rows ordered by subject, value (== on doubles) and position. */
static int by_subject_value_row(const void *a, const void *b) {
    const sw_manifest_row *x = *(const sw_manifest_row *const *)a, *y = *(const sw_manifest_row *const *)b;
    int c = strcmp(x->subject, y->subject);
    if (c) return c;
    if (x->value != y->value) return x->value < y->value ? -1 : 1;
    return (x->line > y->line) - (x->line < y->line);
}

/* The first row in file order that repeats an earlier row's subject and value, with the
 * message naming that earlier row: 1 and *e filled, 0 when no row repeats (-1: out of
 * memory). Sorting makes it O(rows log rows): repeats are neighbours, each group's first
 * member is the earliest row, its second the earliest repeat. */
static int find_repeat(const sw_manifest *m, line_error *e, int *out_line) {
    if (m->row_count < 2) return 0;
    const sw_manifest_row **order = malloc((size_t)m->row_count * sizeof *order);
    if (!order) return -1;
    for (int i = 0; i < m->row_count; i++) order[i] = &m->rows[i];
    qsort(order, (size_t)m->row_count, sizeof *order, by_subject_value_row);
    const sw_manifest_row *repeat = NULL, *first = NULL;
    for (int i = 1; i < m->row_count; i++) {
        const sw_manifest_row *a = order[i - 1], *b = order[i];
        int same_group = strcmp(a->subject, b->subject) == 0 && a->value == b->value;
        int starts_group = i == 1 || strcmp(order[i - 2]->subject, a->subject) != 0 || order[i - 2]->value != a->value;
        if (same_group && starts_group && (!repeat || b->line < repeat->line)) {
            repeat = b;
            first = a;
        }
    }
    free(order);
    if (!repeat) return 0;
    repeat_message(repeat->subject, repeat->value, first->line, e);
    *out_line = repeat->line;
    return 1;
}

/* A data row's three fields checked (text, a finite value, the row cap) and appended, its
 * path resolved against the manifest's directory. Repeats of a subject and value are found
 * once all rows are in (find_repeat). */
static sw_result add_row(sw_manifest *out, const char *path, int line_no, char **f, int *capacity, line_error *e) {
    if (!f[0][0] || strlen(f[0]) >= SW_NAME_MAX || !text_ok(f[0]) || !f[2][0] || !text_ok(f[2])) {
        e->what = "the subject (1 to 63 characters) and the path must be non-empty text";
        return SW_ERROR_SYNTAX;
    }
    char *end;
    errno = 0;
    double v = strtod(f[1], &end);
    if (end == f[1] || *end != '\0' || errno == ERANGE || !isfinite(v)) {
        e->what = "the parameter value is not a finite number: ";
        snprintf(e->detail, sizeof e->detail, "%s", f[1]);
        return SW_ERROR_BAD_NUMBER;
    }
    /* Repeats are found for all rows at once (find_repeat); a row that is not appended must
     * still be reported as a repeat first, as it would have been had it been appended. */
    if (out->row_count == SW_MANIFEST_MAX_ROWS) {
        if (repeat_of(out, f[0], v, e)) return SW_ERROR_DUPLICATE_NAME;
        e->what = "more than 100000 rows";
        return SW_ERROR_LIMIT_EXCEEDED;
    }
    if (out->row_count == *capacity) {
        int grown = *capacity ? *capacity * 2 : 32;
        sw_manifest_row *rows = realloc(out->rows, (size_t)grown * sizeof *rows);
        if (!rows) {
            if (repeat_of(out, f[0], v, e)) return SW_ERROR_DUPLICATE_NAME;
            e->what = "out of memory";
            return SW_ERROR_OUT_OF_MEMORY;
        }
        out->rows = rows;
        *capacity = grown;
    }
    sw_manifest_row *row = &out->rows[out->row_count];
    snprintf(row->subject, sizeof row->subject, "%s", f[0]);
    row->value = v;
    row->line = line_no;
    row->path = resolve(path, f[2]);
    if (!row->path) {
        e->what = "out of memory";
        return SW_ERROR_OUT_OF_MEMORY;
    }
    out->row_count++;
    return SW_OK;
}

sw_result sw_manifest_read(const char *path, sw_manifest *out, sw_error *err) {
    sw__error_clear(err);
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    if (!path) return SW_ERROR_INVALID_ARGUMENT;
    char *data;
    size_t size;
    sw_result r = sw__read_file(path, (size_t)SW_MANIFEST_MAX_ROWS * SW_MANIFEST_MAX_LINE, &data, &size, err);
    if (r != SW_OK) return r;
    if (memchr(data, '\0', size)) {
        return fail(out, err, SW_ERROR_BINARY_DATA, path, 0, "the manifest holds a NUL byte; it must be text", NULL, data);
    }
    int capacity = 0, have_header = 0, line_no = 0;
    char *next = data;
    while (next && *next) {
        char *line = next;
        line_no++;
        char *nl = strchr(line, '\n');
        next = nl ? nl + 1 : NULL;
        if (nl) *nl = '\0';
        size_t len = strlen(line);
        if (len && line[len - 1] == '\r') line[--len] = '\0';
        line_error e = {NULL, ""};
        char *f[3];
        int n = 3;
        if (len >= SW_MANIFEST_MAX_LINE) {
            r = SW_ERROR_LIMIT_EXCEEDED;
            e.what = "the line is longer than 8191 bytes";
        } else if (len == 0 || line[0] == '#') {
            continue;
        } else if ((n = split_tabs(line, f, 3)) != 3) {
            r = SW_ERROR_SYNTAX;
            e.what = "expected 3 tab-separated columns: subject, parameter value, path";
            snprintf(e.detail, sizeof e.detail, " (found %s%d)", n > 3 ? "more than " : "", n > 3 ? 3 : n);
        } else if (!have_header) {
            r = read_header(out, f, &e);
            have_header = 1;
        } else {
            r = add_row(out, path, line_no, f, &capacity, &e);
        }
        if (r != SW_OK) {
            /* a repeat on an earlier line comes first, as when rows were checked one by one */
            line_error repeat = {NULL, ""};
            int repeat_line = 0, found = find_repeat(out, &repeat, &repeat_line);
            if (found > 0) return fail(out, err, SW_ERROR_DUPLICATE_NAME, path, repeat_line, repeat.what, repeat.detail, data);
            return fail(out, err, r, path, line_no, e.what, e.detail, data);
        }
    }
    line_error repeat = {NULL, ""};
    int repeat_line = 0, found = find_repeat(out, &repeat, &repeat_line);
    if (found != 0) {
        if (found < 0) return fail(out, err, SW_ERROR_OUT_OF_MEMORY, path, 0, "out of memory", NULL, data);
        return fail(out, err, SW_ERROR_DUPLICATE_NAME, path, repeat_line, repeat.what, repeat.detail, data);
    }
    free(data);
    if (!have_header) return fail(out, err, SW_ERROR_EMPTY_INPUT, path, 0, "the manifest has no header line", NULL, NULL);
    if (out->row_count == 0) return fail(out, err, SW_ERROR_EMPTY_INPUT, path, 0, "the manifest lists no files", NULL, NULL);
    return SW_OK;
}
