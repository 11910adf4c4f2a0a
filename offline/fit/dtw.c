/* Dynamic time warping of one gait cycle onto a reference cycle (docs/method.md#1-time-alignment)
 * and the time map that undoes it in the timing step (docs/method.md#5-timing). The design is in
 * docs/dtw.md.
 *
 * The core lives in the runtime (src/dtw_core.c), so binding a character at run time aligns
 * exactly as the fit does; this file validates with messages and forms the outputs. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/dtw.h"
#include "dtw_core.h"
#include "io/error_internal.h"
#include "io/finite.h"

#define DEFAULT_BAND SW__DTW_DEFAULT_BAND
#define DEFAULT_SLOPE_FACTOR SW__DTW_DEFAULT_SLOPE_FACTOR

/* The cycle at fractional frame t in [0, frames-1]; exact at whole frames, (1-f) a + f b keeps
 * both ends exact. */
static void cycle_at(const double *x, int frames, int channels, double t, double *out) {
    int i = (int)floor(t);
    if (i < 0) i = 0;
    if (i > frames - 2) i = frames - 2;
    double f = t - (double)i;
    const double *a = x + (size_t)i * (size_t)channels, *b = a + channels;
    for (int c = 0; c < channels; c++) out[c] = (1.0 - f) * a[c] + f * b[c];
}

double sw_time_map_eval(const double *time_map, int ref_frames, double m) {
    if (!time_map || ref_frames < 1 || isnan(m)) return NAN;
    if (ref_frames == 1 || m <= 0.0) return time_map[0];
    if (m >= (double)(ref_frames - 1)) return time_map[ref_frames - 1];
    int i = (int)m;
    double f = m - (double)i;
    return time_map[i] + f * (time_map[i + 1] - time_map[i]);
}

double sw_time_map_invert(const double *time_map, int ref_frames, double t) {
    if (!time_map || ref_frames < 1 || isnan(t)) return NAN;
    if (ref_frames == 1 || t <= time_map[0]) return 0.0;
    if (t >= time_map[ref_frames - 1]) return (double)(ref_frames - 1);
    int a = 0, b = ref_frames - 1; /* invariant: tau[a] <= t < tau[b] */
    while (b - a > 1) {
        int mid = a + (b - a) / 2;
        if (time_map[mid] <= t) a = mid;
        else b = mid;
    }
    double span = time_map[b] - time_map[a];
    return span > 0.0 ? (double)a + (t - time_map[a]) / span : (double)a;
}

sw_result sw_resample_cycle(const double *cycle, int frames, int channels, int out_frames,
                            double *out) {
    if (!cycle || !out || frames < 2 || frames > SW_DTW_MAX_FRAMES || out_frames < 2 ||
        out_frames > SW_DTW_MAX_FRAMES || channels < 1 || channels > SW_DTW_MAX_CHANNELS)
        return SW_ERROR_INVALID_ARGUMENT;
    double scale = (double)(frames - 1) / (double)(out_frames - 1);
    for (int j = 0; j < out_frames; j++) {
        double t = j == out_frames - 1 ? (double)(frames - 1) : (double)j * scale;
        cycle_at(cycle, frames, channels, t, out + (size_t)j * (size_t)channels);
    }
    return SW_OK;
}

/* ---------------------------------------------------------------------------------------
 * The offline entry point: validation with messages, then the core.
 * ------------------------------------------------------------------------------------- */

#define FAIL(...)                                                                              \
    do {                                                                                       \
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, NULL, 0, 0, "sw_dtw_align: " __VA_ARGS__); \
        return SW_ERROR_INVALID_ARGUMENT;                                                      \
    } while (0)

/* The inputs: pointers, counts and caps, weights (finite, >= 0, not all 0; *out_weighted
 * gets how many are > 0) and finite data. */
static sw_result check_inputs(const double *ref, int M, const double *sample, int N, int C, const double *weights,
                              const sw_dtw_result *out, int *out_weighted, sw_error *err) {
    if (!ref || !sample || !weights || !out) FAIL("ref, sample, weights and out must not be NULL");
    if (M < 2 || N < 2 || M > SW_DTW_MAX_FRAMES || N > SW_DTW_MAX_FRAMES)
        FAIL("%d reference and %d sample frames; each cycle needs 2 to %d frames", M, N, SW_DTW_MAX_FRAMES);
    if (C < 1 || C > SW_DTW_MAX_CHANNELS) FAIL("%d channels; needs 1 to %d", C, SW_DTW_MAX_CHANNELS);
    if ((size_t)M * (size_t)N > SW_DTW_MAX_CELLS)
        FAIL("%d x %d cells exceed the cap of %zu; shorten the cycles", M, N, SW_DTW_MAX_CELLS);
    int wcount = 0;
    for (int c = 0; c < C; c++) {
        if (!isfinite(weights[c]) || weights[c] < 0.0)
            FAIL("weight of channel %d is %g; weights must be finite and >= 0", c, weights[c]);
        if (weights[c] > 0.0) wcount++;
    }
    if (wcount == 0) FAIL("all %d weights are 0; give at least one channel a weight", C);
    long at = sw__first_non_finite(ref, (size_t)M * (size_t)C);
    if (at >= 0) FAIL("reference frame %ld channel %ld is %g; data must be finite", at / C, at % C, ref[at]);
    at = sw__first_non_finite(sample, (size_t)N * (size_t)C);
    if (at >= 0) FAIL("sample frame %ld channel %ld is %g; data must be finite", at / C, at % C, sample[at]);
    *out_weighted = wcount;
    return SW_OK;
}

/* The options checked and resolved into the core's limits for an M x N alignment. */
static sw_result resolve_options(const sw_dtw_options *options, int M, int N, sw_dtw_options *o,
                                 sw__dtw_limits *limits, sw_error *err) {
    *o = options ? *options : (sw_dtw_options){0};
    if (!isfinite(o->band) || o->band < 0.0)
        FAIL("band %g; needs a finite value >= 0 (0: the default %g)", o->band, DEFAULT_BAND);
    if (!isfinite(o->slope_factor) || (o->slope_factor != 0.0 && o->slope_factor < 1.0))
        FAIL("slope_factor %g; needs 0 (the default %g) or a finite value >= 1", o->slope_factor,
             DEFAULT_SLOPE_FACTOR);
    if (o->max_run < 0) FAIL("max_run %d; needs 0 (from slope_factor) or a positive run", o->max_run);
    if ((unsigned)o->merge > (unsigned)SW_DTW_MERGE_AVERAGE) FAIL("merge %d is not an sw_dtw_merge", (int)o->merge);
    if (!sw__dtw_limits_resolve(M, N, o->band, o->slope_factor, o->max_run, limits)) {
        double rho = (double)(N - 1) / (double)(M - 1);
        FAIL("runs of at most %d steps cannot warp %d reference onto %d sample frames; "
             "raise max_run to at least %d",
             o->max_run, M, N, (int)ceil((N > M ? rho : 1.0 / rho) - 1e-9) - 1);
    }
    return SW_OK;
}

/* The aligned sample from the time map (interpolated) or, with SW_DTW_MERGE_AVERAGE, the mean
 * of the sample frames lo_n[m]..hi_n[m] a reference frame is matched to. */
static void form_aligned(sw_dtw_result *out, const double *sample, int N, int C, const int *lo_n, const int *hi_n,
                         sw_dtw_merge merge) {
    for (int m = 0; m < out->ref_frames; m++) {
        double *row = out->aligned + (size_t)m * (size_t)C;
        int a = lo_n[m], b = hi_n[m];
        if (merge == SW_DTW_MERGE_AVERAGE && b > a) {
            for (int c = 0; c < C; c++) row[c] = 0.0;
            for (int n = a; n <= b; n++)
                for (int c = 0; c < C; c++) row[c] += sample[(size_t)n * (size_t)C + (size_t)c];
            for (int c = 0; c < C; c++) row[c] /= (double)(b - a + 1);
        } else {
            cycle_at(sample, N, C, out->time_map[m], row);
        }
    }
}

sw_result sw_dtw_align(const double *ref, int ref_frames, const double *sample, int sample_frames,
                       int channels, const double *weights, const sw_dtw_options *options,
                       sw_dtw_result *out, sw_error *err) {
    sw__error_clear(err);
    if (out) memset(out, 0, sizeof *out);
    const int M = ref_frames, N = sample_frames, C = channels;
    int wcount = 0;
    sw_result r = check_inputs(ref, M, sample, N, C, weights, out, &wcount, err);
    if (r != SW_OK) return r;
    sw_dtw_options o;
    sw__dtw_limits limits;
    r = resolve_options(options, M, N, &o, &limits, err);
    if (r != SW_OK) return r;

    /* One work block for the core; the packed channels are no larger than the inputs, the
     * check only matters where size_t is 32 bits. */
    size_t packed = ((size_t)M + (size_t)N) * (size_t)wcount;
    void *work = packed > SIZE_MAX / 4 / sizeof(double) ? NULL : malloc(sw__dtw_work_size(M, N, wcount, &limits));
    int *lo_n = malloc(2 * (size_t)M * sizeof *lo_n), *hi_n = lo_n ? lo_n + M : NULL;
    out->aligned = malloc((size_t)M * (size_t)C * sizeof *out->aligned);
    out->time_map = malloc((size_t)M * sizeof *out->time_map);
    out->path = malloc(2 * ((size_t)M + (size_t)N - 1) * sizeof *out->path);
    if (!work || !lo_n || !out->aligned || !out->time_map || !out->path) {
        free(work);
        free(lo_n);
        sw_dtw_result_free(out);
        sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, NULL, 0, 0,
                      "sw_dtw_align: out of memory for %d x %d cells", M, N);
        return SW_ERROR_OUT_OF_MEMORY;
    }
    double total = 0.0;
    int status = sw__dtw_core(ref, M, sample, N, C, weights, &limits, work, out->path, &out->path_length,
                              out->time_map, lo_n, hi_n, &total);
    free(work);
    if (status != SW__DTW_OK) {
        free(lo_n);
        sw_dtw_result_free(out);
        if (status == SW__DTW_OVERFLOW) FAIL("weighted values would overflow the path costs; rescale the data or weights");
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, NULL, 0, 0,
                      "sw_dtw_align: no warping path fits band %g with runs of at most %d sample / "
                      "%d reference steps; widen the band or allow longer runs",
                      o.band == 0.0 ? DEFAULT_BAND : o.band, limits.run_sample, limits.run_ref);
        return SW_ERROR_INVALID_ARGUMENT;
    }
    out->ref_frames = M;
    out->sample_frames = N;
    out->channels = C;
    form_aligned(out, sample, N, C, lo_n, hi_n, o.merge);
    free(lo_n);
    out->cost = total / (double)(M + N - 1);
    return SW_OK;
}

void sw_dtw_result_free(sw_dtw_result *r) {
    if (!r) return;
    free(r->aligned);
    free(r->time_map);
    free(r->path);
    memset(r, 0, sizeof *r);
}
