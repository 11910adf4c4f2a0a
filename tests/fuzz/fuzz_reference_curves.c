/*
 * libFuzzer target: the pooled reference curves reader (CSV) on arbitrary bytes. Beyond not
 * crashing, what it returns must hold the reader's promises (abort otherwise):
 * - success: at least SW_CURVES_MIN_SAMPLES points, the level condition present, every mean
 *   and SD of a present condition finite and every SD >= 0, absent conditions without curves;
 * - failure: the result in *err, a message, and a line within the text.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "slopewalk/slopewalk_offline.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define FAIL(...)                                          \
    do {                                                   \
        fprintf(stderr, "reference curves: " __VA_ARGS__); \
        fputc('\n', stderr);                               \
        abort();                                           \
    } while (0)

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    sw_reference_curves c;
    sw_error err;
    sw_result r = sw_reference_curves_read_memory(data, size, "fuzz.csv", &c, &err);
    int lines = 1;
    for (size_t i = 0; i < size; i++) lines += data[i] == '\n';
    if (r != SW_OK) {
        if (err.result != r || !err.message[0]) FAIL("result %d without its message", (int)r);
        if (err.line < 0 || err.line > lines) FAIL("line %d of a text of %d lines", err.line, lines);
        if (c.values) FAIL("a failed read left values");
        return 0;
    }
    if (c.sample_count < SW_CURVES_MIN_SAMPLES || !c.present[SW_RAMP_LEVEL]) FAIL("%d points, level %d", c.sample_count, c.present[SW_RAMP_LEVEL]);
    for (int k = 0; k < SW_RAMP_CONDITION_COUNT; k++)
        for (int j = 0; j < SW_SAGITTAL_COUNT; j++) {
            if (!c.present[k]) {
                if (c.mean[k][j] || c.sd[k][j]) FAIL("an absent condition has curves");
                continue;
            }
            for (int i = 0; i < c.sample_count; i++)
                if (!isfinite(c.mean[k][j][i]) || !isfinite(c.sd[k][j][i]) || c.sd[k][j][i] < 0.0)
                    FAIL("condition %d joint %d point %d: mean %g, SD %g", k, j, i, c.mean[k][j][i], c.sd[k][j][i]);
        }
    sw_reference_curves_free(&c);
    return 0;
}
