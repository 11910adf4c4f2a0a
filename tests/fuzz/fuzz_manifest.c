/*
 * libFuzzer target: the manifest reader on arbitrary bytes. Beyond not crashing, what it
 * returns must hold the reader's promises (abort otherwise, which libFuzzer reports):
 * - success: at least one row; every subject 1..63 bytes of text; every value finite; no
 *   subject twice at one value; lines increasing; relative paths resolved against the
 *   manifest's directory ("fuzz/");
 * - failure: a result code other than SW_OK in *err, a message, and a line within the text.
 */
#define _POSIX_C_SOURCE 200809L /* strnlen */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/slopewalk_offline.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define FAIL(...)                                  \
    do {                                           \
        fprintf(stderr, "manifest: " __VA_ARGS__); \
        fputc('\n', stderr);                       \
        abort();                                   \
    } while (0)

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    sw_manifest m;
    sw_error err;
    sw_result r = sw_manifest_read_memory(data, size, "fuzz/m.tsv", &m, &err);
    int lines = 1;
    for (size_t i = 0; i < size; i++) lines += data[i] == '\n';
    if (r != SW_OK) {
        if (err.result != r || !err.message[0]) FAIL("result %d without its message", (int)r);
        if (err.line < 0 || err.line > lines) FAIL("line %d of a text of %d lines", err.line, lines);
        if (m.row_count != 0 || m.rows) FAIL("a failed read left rows");
        return 0;
    }
    if (m.row_count < 1) FAIL("no rows, yet success");
    for (int i = 0; i < m.row_count; i++) {
        const sw_manifest_row *row = &m.rows[i];
        size_t n = strnlen(row->subject, sizeof row->subject);
        if (n < 1 || n >= sizeof row->subject) FAIL("row %d: subject of %zu bytes", i, n);
        for (size_t k = 0; k < n; k++)
            if ((unsigned char)row->subject[k] < 0x20) FAIL("row %d: a control byte in the subject", i);
        if (!isfinite(row->value)) FAIL("row %d: value %g", i, row->value);
        if (!row->path || !row->path[0]) FAIL("row %d: no path", i);
        if (row->path[0] != '/' && strncmp(row->path, "fuzz/", 5) != 0) FAIL("row %d: path '%s' not resolved", i, row->path);
        if (row->line < 1 || row->line > lines || (i && row->line <= m.rows[i - 1].line)) FAIL("row %d: line %d", i, row->line);
        for (int j = 0; j < i; j++)
            if (m.rows[j].value == row->value && strcmp(m.rows[j].subject, row->subject) == 0)
                FAIL("rows %d and %d repeat a subject and value", j, i);
    }
    sw_manifest_free(&m);
    return 0;
}
