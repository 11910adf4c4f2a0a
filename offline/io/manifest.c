/* Manifests: the TSV that says which file is which person at which parameter value. */
#include <errno.h>
#include <math.h>
#include <stdint.h>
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

/* The rows by subject and value, so that a repeated row is found at once, also in a manifest
 * of SW_MANIFEST_MAX_ROWS rows: open addressing, slots hold a row's index + 1 (0: empty),
 * never more than half full. */
typedef struct row_index {
    int *slots;
    size_t mask;
} row_index;

static size_t row_hash(const char *subject, double value) {
    uint64_t h = 1469598103934665603ull; /* FNV-1a over the subject and the value's bytes */
    for (const unsigned char *p = (const unsigned char *)subject; *p; p++) h = (h ^ *p) * 1099511628211ull;
    if (value == 0.0) value = 0.0; /* -0 == 0: one hash for both */
    uint64_t bits;
    memcpy(&bits, &value, sizeof bits);
    for (int i = 0; i < 8; i++) h = (h ^ ((bits >> (8 * i)) & 0xffu)) * 1099511628211ull;
    return (size_t)h;
}

/* The earlier row with this subject and value, or -1. */
static int index_find(const row_index *ix, const sw_manifest *m, const char *subject, double value) {
    if (!ix->slots) return -1;
    for (size_t i = row_hash(subject, value) & ix->mask;; i = (i + 1) & ix->mask) {
        int slot = ix->slots[i];
        if (!slot) return -1;
        const sw_manifest_row *row = &m->rows[slot - 1];
        if (row->value == value && strcmp(row->subject, subject) == 0) return slot - 1;
    }
}

static void index_insert(row_index *ix, const sw_manifest *m, int r) {
    for (size_t i = row_hash(m->rows[r].subject, m->rows[r].value) & ix->mask;; i = (i + 1) & ix->mask) {
        if (!ix->slots[i]) {
            ix->slots[i] = r + 1;
            return;
        }
    }
}

/* Adds row r, the last of m; 0 when out of memory. */
static int index_add(row_index *ix, const sw_manifest *m, int r) {
    if (!ix->slots || 2 * ((size_t)r + 1) > ix->mask + 1) {
        size_t capacity = ix->slots ? 2 * (ix->mask + 1) : 64;
        int *slots = calloc(capacity, sizeof *slots);
        if (!slots) return 0;
        free(ix->slots);
        ix->slots = slots;
        ix->mask = capacity - 1;
        for (int earlier = 0; earlier < r; earlier++) index_insert(ix, m, earlier);
    }
    index_insert(ix, m, r);
    return 1;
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

/* A data row's three fields checked (text, a finite value, no repeat of a subject and value,
 * the row cap) and appended, its path resolved against the manifest's directory. */
static sw_result add_row(sw_manifest *out, const char *path, int line_no, char **f, int *capacity, row_index *index,
                         line_error *e) {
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
    int earlier = index_find(index, out, f[0], v);
    if (earlier >= 0) {
        e->what = "a second row for ";
        snprintf(e->detail, sizeof e->detail, "%s at %g (first on line %d)", f[0], v, out->rows[earlier].line);
        return SW_ERROR_DUPLICATE_NAME;
    }
    if (out->row_count == SW_MANIFEST_MAX_ROWS) {
        e->what = "more than 100000 rows";
        return SW_ERROR_LIMIT_EXCEEDED;
    }
    if (out->row_count == *capacity) {
        int grown = *capacity ? *capacity * 2 : 32;
        sw_manifest_row *rows = realloc(out->rows, (size_t)grown * sizeof *rows);
        if (!rows) {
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
    if (!index_add(index, out, out->row_count - 1)) {
        e->what = "out of memory";
        return SW_ERROR_OUT_OF_MEMORY;
    }
    return SW_OK;
}

/* Parses the text in data (size bytes and a NUL after them; modified in place, freed here).
 * path names the manifest in messages and is where relative paths start from. */
static sw_result parse_lines(char *data, size_t size, const char *path, sw_manifest *out, row_index *index,
                             sw_error *err) {
    sw_result r = SW_OK;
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
            r = add_row(out, path, line_no, f, &capacity, index, &e);
        }
        if (r != SW_OK) return fail(out, err, r, path, line_no, e.what, e.detail, data);
    }
    free(data);
    if (!have_header) return fail(out, err, SW_ERROR_EMPTY_INPUT, path, 0, "the manifest has no header line", NULL, NULL);
    if (out->row_count == 0) return fail(out, err, SW_ERROR_EMPTY_INPUT, path, 0, "the manifest lists no files", NULL, NULL);
    return SW_OK;
}

static sw_result parse(char *data, size_t size, const char *path, sw_manifest *out, sw_error *err) {
    row_index index = {NULL, 0};
    sw_result r = parse_lines(data, size, path, out, &index, err);
    free(index.slots);
    return r;
}

sw_result sw_manifest_read(const char *path, sw_manifest *out, sw_error *err) {
    sw__error_clear(err);
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    if (!path) return SW_ERROR_INVALID_ARGUMENT;
    char *data;
    size_t size;
    sw_result r = sw__read_file(path, SW_MANIFEST_MAX_SIZE, &data, &size, err);
    if (r != SW_OK) return r;
    return parse(data, size, path, out, err);
}

sw_result sw_manifest_read_memory(const void *data, size_t size, const char *name, sw_manifest *out,
                                  sw_error *err) {
    sw__error_clear(err);
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    if (!name) name = "<memory>";
    char *copy;
    sw_result r = sw__copy_text(data, size, SW_MANIFEST_MAX_SIZE, name, &copy, err);
    if (r != SW_OK) return r;
    return parse(copy, size, name, out, err);
}
