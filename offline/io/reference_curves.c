/* Pooled reference gait curves from CSV (slopewalk/offline/curves.h): the between-person mean
 * and SD of the sagittal angles per condition, as published summaries give them. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/curves.h"
#include "io/bvh_number.h"
#include "io/error_internal.h"
#include "io/fs.h"

#define MAX_COLUMNS 64
#define MAX_ROWS (SW_RAMP_CONDITION_COUNT * SW_CURVES_MAX_SAMPLES)
#define VALUES_PER_ROW (2 * SW_SAGITTAL_COUNT)
#define MAX_SIZE ((size_t)MAX_ROWS * 1024) /* bytes of text */

void sw_reference_curves_free(sw_reference_curves *c) {
    if (!c) return;
    free(c->values);
    memset(c, 0, sizeof *c);
}

static sw_result fail(sw_error *err, sw_result r, const char *file, int line, int column, const char *format, ...)
    SW_PRINTF(6, 7);
static sw_result fail(sw_error *err, sw_result r, const char *file, int line, int column, const char *format, ...) {
    char message[SW_ERROR_MESSAGE_MAX];
    va_list args;
    va_start(args, format);
    vsnprintf(message, sizeof message, format, args);
    va_end(args);
    sw__error_set(err, r, file, line, column, "%s", message);
    return r;
}

/* Splits a line at commas into fields (trimmed of blanks and one pair of double quotes);
 * columns[i] gets each field's 1-based column. Returns the count, or MAX_COLUMNS + 1. */
static int split(char *line, char **fields, int *columns) {
    int n = 0;
    char *p = line;
    for (;;) {
        if (n == MAX_COLUMNS) return MAX_COLUMNS + 1;
        char *comma = strchr(p, ',');
        if (comma) *comma = '\0';
        while (*p == ' ' || *p == '\t') p++;
        columns[n] = (int)(p - line) + 1;
        size_t len = strlen(p);
        while (len && (p[len - 1] == ' ' || p[len - 1] == '\t')) p[--len] = '\0';
        if (len >= 2 && p[0] == '"' && p[len - 1] == '"') {
            p[len - 1] = '\0';
            p++;
        }
        fields[n++] = p;
        if (!comma) return n;
        p = comma + 1;
    }
}

/* The column names of the six values, in the order of sw_reference_curves (mean, sd per joint). */
static const char *const value_columns[VALUES_PER_ROW] = {
    "hip_flexion_mean_deg",        "hip_flexion_sd_deg",        "knee_flexion_mean_deg",
    "knee_flexion_sd_deg",         "ankle_dorsiflexion_mean_deg", "ankle_dorsiflexion_sd_deg"};

typedef struct row {
    int condition, line;
    double phase;
    double v[VALUES_PER_ROW];
} row;

/* Where the header put the columns the reader needs. */
typedef struct header {
    int columns; /* fields in the header line; 0 before it */
    int condition, phase, value[VALUES_PER_ROW];
} header;

/* Reads the header line's n fields into *h; a missing column is an error naming it. */
static sw_result read_header(header *h, char **f, int n, const char *path, int line_no, sw_error *err) {
    h->columns = n;
    h->condition = h->phase = -1;
    for (int k = 0; k < VALUES_PER_ROW; k++) h->value[k] = -1;
    for (int i = 0; i < n; i++) {
        if (strcmp(f[i], "condition") == 0) h->condition = i;
        if (strcmp(f[i], "phase_pct") == 0) h->phase = i;
        for (int k = 0; k < VALUES_PER_ROW; k++)
            if (strcmp(f[i], value_columns[k]) == 0) h->value[k] = i;
    }
    const char *missing = h->condition < 0 ? "condition" : h->phase < 0 ? "phase_pct" : NULL;
    for (int k = 0; !missing && k < VALUES_PER_ROW; k++)
        if (h->value[k] < 0) missing = value_columns[k];
    if (missing) return fail(err, SW_ERROR_SYNTAX, path, line_no, 0, "the header has no column '%s'", missing);
    return SW_OK;
}

/* Reads one data line's fields (columns: their 1-based columns) into *rw: its condition, its
 * phase and the six values, each a finite number, the SDs not negative. */
static sw_result read_row(const header *h, char **f, const int *columns, const char *path, int line_no, row *rw,
                          sw_error *err) {
    rw->line = line_no;
    rw->condition = -1;
    for (int c = 0; c < SW_RAMP_CONDITION_COUNT; c++)
        if (strcmp(f[h->condition], sw_ramp_condition_name((sw_ramp_condition)c)) == 0) rw->condition = c;
    if (rw->condition < 0)
        return fail(err, SW_ERROR_SYNTAX, path, line_no, columns[h->condition],
                    "the condition '%.40s' is not level, incline or decline", f[h->condition]);
    for (int k = -1; k < VALUES_PER_ROW; k++) {
        int col = k < 0 ? h->phase : h->value[k];
        const char *end;
        double v;
        sw__number_status st = sw__number_parse(f[col], &end, &v);
        const char *name = k < 0 ? "phase_pct" : value_columns[k];
        if (st == SW__NUMBER_OUT_OF_MEMORY)
            return fail(err, SW_ERROR_OUT_OF_MEMORY, path, line_no, columns[col], "out of memory");
        if (st == SW__NUMBER_NOT_FINITE)
            return fail(err, SW_ERROR_NON_FINITE, path, line_no, columns[col], "%s is not finite", name);
        if (st != SW__NUMBER_OK || !f[col][0] || *end)
            return fail(err, SW_ERROR_BAD_NUMBER, path, line_no, columns[col], "%s '%.40s' is not a number", name,
                        f[col]);
        if (k >= 0 && (k & 1) && v < 0.0)
            return fail(err, SW_ERROR_BAD_NUMBER, path, line_no, columns[col], "%s %g is negative", name, v);
        if (k < 0) rw->phase = v;
        else rw->v[k] = v;
    }
    return SW_OK;
}

static sw_result parse_rows(const char *path, char *data, row **out_rows, int *out_count, sw_error *err) {
    header h = {0};
    int line_no = 0, count = 0, capacity = 0;
    row *rows = NULL;
    sw_result r = SW_OK;
    for (char *next = data; r == SW_OK && next && *next;) {
        char *line = next;
        line_no++;
        char *nl = strchr(line, '\n');
        next = nl ? nl + 1 : NULL;
        if (nl) *nl = '\0';
        size_t len = strlen(line);
        if (len && line[len - 1] == '\r') line[--len] = '\0';
        if (len == 0 || line[0] == '#') continue;
        char *f[MAX_COLUMNS];
        int columns[MAX_COLUMNS];
        int n = split(line, f, columns);
        if (n > MAX_COLUMNS) {
            r = fail(err, SW_ERROR_LIMIT_EXCEEDED, path, line_no, 0, "more than %d columns", MAX_COLUMNS);
        } else if (!h.columns) {
            r = read_header(&h, f, n, path, line_no, err);
        } else if (n != h.columns) {
            r = fail(err, SW_ERROR_SYNTAX, path, line_no, 0, "%d columns, the header has %d", n, h.columns);
        } else if (count == MAX_ROWS) {
            r = fail(err, SW_ERROR_LIMIT_EXCEEDED, path, line_no, 0, "more than %d rows", MAX_ROWS);
        } else {
            if (count == capacity) {
                capacity = capacity ? capacity * 2 : 512;
                row *grown = realloc(rows, (size_t)capacity * sizeof *grown);
                if (!grown) {
                    r = fail(err, SW_ERROR_OUT_OF_MEMORY, path, line_no, 0, "out of memory");
                    break;
                }
                rows = grown;
            }
            r = read_row(&h, f, columns, path, line_no, &rows[count], err);
            count++;
        }
    }
    if (r == SW_OK && !h.columns) r = fail(err, SW_ERROR_EMPTY_INPUT, path, 0, 0, "the file has no header line");
    if (r != SW_OK) {
        free(rows);
        return r;
    }
    *out_rows = rows;
    *out_count = count;
    return SW_OK;
}

/* Rows of each condition in phase order 0, 100/n, ..., the same n for every condition. */
static sw_result gather(const char *path, const row *rows, int count, sw_reference_curves *out, sw_error *err) {
    int n[SW_RAMP_CONDITION_COUNT] = {0};
    for (int i = 0; i < count; i++) n[rows[i].condition]++;
    if (!n[SW_RAMP_LEVEL]) return fail(err, SW_ERROR_SYNTAX, path, 0, 0, "no 'level' rows (the level curves are required)");
    int samples = 0;
    for (int c = 0; c < SW_RAMP_CONDITION_COUNT; c++) {
        if (!n[c]) continue;
        if (samples && n[c] != samples)
            return fail(err, SW_ERROR_FRAME_MISMATCH, path, 0, 0, "'%s' has %d rows, '%s' %d: every condition needs the same",
                        sw_ramp_condition_name((sw_ramp_condition)c), n[c], sw_ramp_condition_name(SW_RAMP_LEVEL), samples);
        samples = n[c];
    }
    if (samples < SW_CURVES_MIN_SAMPLES)
        return fail(err, SW_ERROR_FRAME_MISMATCH, path, 0, 0, "%d points per condition, fewer than %d", samples,
                    SW_CURVES_MIN_SAMPLES);
    out->sample_count = samples;
    out->values = malloc((size_t)SW_RAMP_CONDITION_COUNT * VALUES_PER_ROW * (size_t)samples * sizeof *out->values);
    if (!out->values) return fail(err, SW_ERROR_OUT_OF_MEMORY, path, 0, 0, "out of memory");
    int seen[SW_RAMP_CONDITION_COUNT] = {0};
    for (int c = 0; c < SW_RAMP_CONDITION_COUNT; c++) {
        out->present[c] = n[c] > 0;
        for (int j = 0; out->present[c] && j < SW_SAGITTAL_COUNT; j++) {
            double *base = out->values + ((size_t)c * VALUES_PER_ROW + 2 * (size_t)j) * (size_t)samples;
            out->mean[c][j] = base;
            out->sd[c][j] = base + samples;
        }
    }
    for (int i = 0; i < count; i++) {
        const row *rw = &rows[i];
        int c = rw->condition, k = seen[c]++;
        double want = 100.0 * k / (samples - 1);
        if (fabs(rw->phase - want) > 0.01)
            return fail(err, SW_ERROR_SYNTAX, path, rw->line, 0,
                        "phase_pct %g: the %s rows must run 0, %g, %g, ..., 100 in order (this one should be %g)",
                        rw->phase, sw_ramp_condition_name((sw_ramp_condition)c), 100.0 / (samples - 1),
                        200.0 / (samples - 1), want);
        for (int j = 0; j < SW_SAGITTAL_COUNT; j++) {
            double *base = out->values + ((size_t)c * VALUES_PER_ROW + 2 * (size_t)j) * (size_t)samples;
            base[k] = rw->v[2 * j];
            base[samples + k] = rw->v[2 * j + 1];
        }
    }
    return SW_OK;
}

/* Parses the text in data (size bytes and a NUL after them; freed here). */
static sw_result parse(char *data, size_t size, const char *path, sw_reference_curves *out, sw_error *err) {
    if (memchr(data, '\0', size)) {
        free(data);
        return fail(err, SW_ERROR_BINARY_DATA, path, 0, 0, "the file holds a NUL byte; it must be text");
    }
    row *rows = NULL;
    int count = 0;
    sw_result r = parse_rows(path, data, &rows, &count, err);
    free(data);
    if (r == SW_OK) r = gather(path, rows, count, out, err);
    free(rows);
    if (r != SW_OK) sw_reference_curves_free(out);
    return r;
}

sw_result sw_reference_curves_read_file(const char *path, sw_reference_curves *out, sw_error *err) {
    sw__error_clear(err);
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    if (!path) return SW_ERROR_INVALID_ARGUMENT;
    char *data;
    size_t size;
    sw_result r = sw__read_file(path, MAX_SIZE, &data, &size, err);
    if (r != SW_OK) return r;
    return parse(data, size, path, out, err);
}

sw_result sw_reference_curves_read_memory(const void *data, size_t size, const char *name, sw_reference_curves *out,
                                          sw_error *err) {
    sw__error_clear(err);
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    if (!name) name = "<memory>";
    char *copy;
    sw_result r = sw__copy_text(data, size, MAX_SIZE, name, &copy, err);
    if (r != SW_OK) return r;
    return parse(copy, size, name, out, err);
}
