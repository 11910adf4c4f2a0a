/*
 * libFuzzer target: the model writer -> the runtime's loader, on fit results made from the
 * input bytes (skeletons, counts, names and values, with NaN, infinities, 1e30, values past
 * float's range and denormals among them). The writer promises never to write a file the
 * loader refuses, and the loader to give back what was written; both are checked:
 * - a model the writer accepts loads (else abort: a finding);
 * - every count, name, index and double comes back exactly, every array as the float of the
 *   written double;
 * - writing twice gives the same bytes (the format is deterministic).
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_input.h"
#include "slopewalk/slopewalk_offline.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* A value: usually an ordinary number, sometimes one of the values that break things. */
static double value(bytes_in *in, double dflt) {
    static const double odd[] = {0.0, -0.0, 1.0, -1.0, 1e30, -1e30, 3.0e38, 3.5e38, -3.5e38, 1e300, 4.9e-324,
                                 1e-310, 1.1754943508222875e-38, 0.5, 2.0};
    int b = take(in, -1);
    if (b < 0) return dflt;
    if (b < 200) return (b - 100) * 0.37 + (take(in, 0) - 128) / 512.0;
    if (b < 200 + (int)(sizeof odd / sizeof odd[0])) return odd[b - 200];
    if (b == 250) return NAN;
    if (b == 251) return INFINITY;
    if (b == 252) return -INFINITY;
    uint64_t u = 0;
    for (int i = 0; i < 8; i++) u = u << 8 | (uint64_t)take(in, 0);
    double d;
    memcpy(&d, &u, sizeof d);
    return d;
}

static int small(bytes_in *in, int modulo, int dflt) {
    int b = take(in, -1);
    return b < 0 ? dflt : b % modulo;
}

#define FAIL(...)                                   \
    do {                                            \
        fprintf(stderr, "round trip: " __VA_ARGS__); \
        fputc('\n', stderr);                        \
        abort();                                    \
    } while (0)

static void same_f32(const float *got, const double *want, size_t n, const char *what) {
    for (size_t i = 0; i < n; i++)
        if (memcmp(&got[i], &(float){(float)want[i]}, sizeof(float)) != 0)
            FAIL("%s[%zu]: wrote %.9g, read %.9g", what, i, want[i], (double)got[i]);
}

static void same_f64(double got, double want, const char *what) {
    if (memcmp(&got, &want, sizeof got) != 0) FAIL("%s: wrote %.17g, read %.17g", what, want, got);
}

/* Everything the loader gives back against what was written. */
static void compare(const sw_model *model, const sw_model_data *d) {
    const sw_skeleton *sk = d->skeleton;
    sw_model_info info;
    sw_model_get_info(model, &info);
    size_t mc = (size_t)d->frame_count * (size_t)sk->channel_count;
    if (info.channel_count != sk->channel_count || info.frame_count != d->frame_count ||
        info.joint_count != sk->joint_count || info.people_count != d->people_count ||
        info.sample_count != d->sample_count || info.side_count != d->side_count || info.dtw_max_run != d->dtw_max_run)
        FAIL("the counts differ");
    if (strcmp(info.parameter, d->parameter) != 0) FAIL("parameter '%s' read as '%s'", d->parameter, info.parameter);
    same_f64(info.parameter_min, d->parameter_min, "parameter_min");
    same_f64(info.parameter_max, d->parameter_max, "parameter_max");
    same_f64(info.reference_duration, d->reference_duration, "reference_duration");
    same_f64(info.dtw_band, d->dtw_band, "dtw_band");
    same_f64(info.dtw_slope_factor, d->dtw_slope_factor, "dtw_slope_factor");
    for (int j = 0; j < sk->joint_count; j++) {
        const sw_joint *w = &sk->joints[j];
        sw_model_joint r;
        if (sw_model_get_joint(model, j, &r) != SW_OK) FAIL("joint %d is missing", j);
        if (strcmp(r.name, w->name) != 0 || r.parent != w->parent || r.channel_count != w->channel_count ||
            r.first_channel != w->first_channel || r.has_end_site != (w->has_end_site != 0))
            FAIL("joint %d differs", j);
        for (int k = 0; k < 3; k++) {
            same_f64(r.offset[k], w->offset[k], "offset");
            if (w->has_end_site) same_f64(r.end_site[k], w->end_site[k], "end site");
        }
        for (int c = 0; c < w->channel_count; c++)
            if (r.channels[c] != (unsigned char)w->channels[c]) FAIL("joint %d channel %d differs", j, c);
    }
    same_f32(sw_model_reference(model), d->reference, mc, "reference");
    same_f32(sw_model_mean(model), d->mean, mc, "mean");
    same_f32(sw_model_weights(model), d->weights, (size_t)sk->channel_count, "weights");
    same_f32(sw_model_channel_ranges(model), d->ranges, 2 * (size_t)sk->channel_count, "ranges");
    for (int s = 0; s < d->side_count; s++) {
        const sw_model_side_data *w = &d->sides[s];
        sw_model_side r;
        if (sw_model_get_side(model, w->side, &r) != SW_OK) FAIL("side %d is missing", w->side);
        if (r.component_count != w->component_count) FAIL("side %d: K differs", s);
        same_f64(r.cycle_intercept, w->cycle_intercept, "cycle_intercept");
        same_f64(r.cycle_slope, w->cycle_slope, "cycle_slope");
        for (int q = 0; q < w->component_count; q++) {
            if (r.pca_index[q] != w->pca_index[q]) FAIL("side %d: pca_index differs", s);
            same_f64(r.r[q], w->r[q], "r");
            same_f64(r.intercept[q], w->intercept[q], "intercept");
            same_f64(r.slope[q], w->slope[q], "slope");
        }
        same_f32(r.components, w->components, (size_t)w->component_count * mc, "components");
        sw_model_gait g;
        sw_result gr = sw_model_get_gait(model, w->side, &g);
        if (w->stride_intercept == 0.0) {
            if (gr != SW_ERROR_MISSING_SECTION) FAIL("side %d: gait lines read that were not written", s);
        } else {
            if (gr != SW_OK) FAIL("side %d: the gait lines are missing", s);
            same_f64(g.stride_intercept, w->stride_intercept, "stride_intercept");
            same_f64(g.stride_slope, w->stride_slope, "stride_slope");
            same_f64(g.ground_linear, w->ground_linear, "ground_linear");
            same_f64(g.ground_square, w->ground_square, "ground_square");
        }
        const float *dir = sw_model_direction(model, w->side);
        for (size_t i = 0; dir && i < mc; i++)
            if (!isfinite(dir[i])) FAIL("side %d: direction[%zu] is not finite", s, i);
    }
}

static double *values(bytes_in *in, size_t n, double dflt) {
    double *v = malloc((n ? n : 1) * sizeof *v);
    for (size_t i = 0; i < n; i++) v[i] = value(in, dflt);
    return v;
}

/* Joint j from the input: sometimes a bad name, parent, channel layout or value. `channels` is
 * the count of the joints before it. */
static void make_joint(bytes_in *in, int j, int channels, sw_joint *jt) {
    int naming = small(in, 16, 0);
    if (naming == 13) snprintf(jt->name, sizeof jt->name, "bad name");
    else if (naming == 14) memset(jt->name, 'n', SW_NAME_MAX - 1);
    else if (naming == 15) jt->name[0] = '\0';
    else snprintf(jt->name, sizeof jt->name, "joint%d", naming == 12 ? 0 : j);
    int parenting = small(in, 16, 0);
    jt->parent = j == 0 ? (parenting == 15 ? 0 : -1) : parenting < 12 ? parenting % j : parenting == 12 ? -1 : parenting == 13 ? -5 : j;
    for (int k = 0; k < 3; k++) jt->offset[k] = value(in, 1.0);
    jt->channel_count = small(in, 8, 3);
    if (jt->channel_count > 6) jt->channel_count = j == 0 ? 6 : 0;
    for (int c = 0; c < jt->channel_count; c++) jt->channels[c] = (sw_channel_type)small(in, 7, c % 6);
    jt->first_channel = small(in, 32, 0) == 31 ? channels + 1 : channels;
    jt->has_end_site = small(in, 2, 0);
    for (int k = 0; jt->has_end_site && k < 3; k++) jt->end_site[k] = value(in, 2.0);
}

/* Up to 8 joints into joints[], and the skeleton over them (its channel count sometimes off by one). */
static sw_skeleton make_skeleton(bytes_in *in, sw_joint joints[8]) {
    memset(joints, 0, 8 * sizeof *joints);
    int joint_count = 1 + small(in, 8, 1);
    int channels = 0;
    for (int j = 0; j < joint_count; j++) {
        make_joint(in, j, channels, &joints[j]);
        channels += joints[j].channel_count;
    }
    sw_skeleton skeleton = {joint_count, channels, joints};
    if (small(in, 32, 0) == 31) skeleton.channel_count++;
    return skeleton;
}

/* META's counts, parameter and DTW options. */
static void make_meta(bytes_in *in, sw_model_data *d) {
    d->frame_count = 2 + small(in, 10, 4);
    d->sample_count = 1 + small(in, 16, 5);
    if (small(in, 64, 0) == 63) d->sample_count = 2000000;
    d->people_count = small(in, 8, 2);
    d->parameter = small(in, 16, 0) == 15 ? "a parameter" : "slope_deg";
    d->parameter_min = value(in, 0.0);
    d->parameter_max = value(in, 20.0);
    d->reference_duration = value(in, 1.1);
    d->dtw_band = value(in, 0.2);
    d->dtw_slope_factor = value(in, 2.0);
    d->dtw_max_run = small(in, 64, 0) == 63 ? 5000 : small(in, 8, 0);
}

/* The reference, mean, weights and ranges (C channels, mc values a cycle) into owned[0..3]. */
static void make_arrays(bytes_in *in, sw_model_data *d, int C, size_t mc, double *owned[4]) {
    double *reference = values(in, mc, 1.0), *mean = values(in, mc, 0.5);
    double *weights = values(in, (size_t)(C > 0 ? C : 0), 1.0);
    double *ranges = values(in, 2 * (size_t)(C > 0 ? C : 0), 0.0);
    for (int c = 0; c < C && small(in, 2, 1); c++) { /* ordered ranges, most of the time */
        double lo = ranges[2 * c], hi = ranges[2 * c + 1];
        if (lo > hi) {
            ranges[2 * c] = hi;
            ranges[2 * c + 1] = lo;
        }
    }
    d->reference = owned[0] = reference;
    d->mean = owned[1] = mean;
    d->weights = owned[2] = weights;
    d->ranges = owned[3] = ranges;
}

/* Side s: its components and lines; its arrays into owned[0..3]. */
static void make_side(bytes_in *in, sw_model_side_data *side, int s, size_t mc, int pca_index[4], double *owned[4]) {
    side->side = small(in, 16, 0) == 15 ? 1 - s : s;
    int K = side->component_count = 1 + small(in, 4, 1);
    for (int q = 0; q < K; q++) pca_index[q] = small(in, 16, q);
    side->pca_index = pca_index;
    side->r = owned[0] = values(in, (size_t)K, 0.9);
    side->intercept = owned[1] = values(in, (size_t)K, 0.0);
    side->slope = owned[2] = values(in, (size_t)K, 0.1);
    side->components = owned[3] = values(in, (size_t)K * mc, 0.01);
    side->cycle_intercept = value(in, 1.1);
    side->cycle_slope = value(in, 0.01);
    side->stride_intercept = small(in, 4, 1) ? value(in, 1.3) : 0.0; /* 0: no gait lines */
    side->stride_slope = value(in, 0.005);
    side->ground_linear = value(in, -0.002);
    side->ground_square = value(in, -0.0001);
}

/* What the writer accepts, the loader must load and give back, and writing it twice must give
 * the same bytes. */
static void round_trip(const sw_model_data *d) {
    unsigned char *file = NULL, *again = NULL;
    size_t file_size = 0, again_size = 0;
    sw_error err;
    if (sw_model_write_memory(d, &file, &file_size, &err) == SW_OK) {
        sw_model *model = NULL;
        sw_result r = sw_model_load_memory(file, file_size, NULL, &model);
        if (r != SW_OK) FAIL("the writer wrote a model the loader refuses: %s", sw_result_string(r));
        compare(model, d);
        sw_model_destroy(model);
        if (sw_model_write_memory(d, &again, &again_size, &err) != SW_OK || again_size != file_size ||
            memcmp(again, file, file_size) != 0)
            FAIL("writing the same data twice gave different bytes");
    }
    free(file);
    free(again);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    bytes_in in = {data, size};
    sw_joint joints[8];
    sw_skeleton skeleton = make_skeleton(&in, joints);
    int C = skeleton.channel_count;
    sw_model_data d;
    memset(&d, 0, sizeof d);
    d.skeleton = &skeleton;
    make_meta(&in, &d);
    size_t mc = (size_t)d.frame_count * (size_t)(C > 0 ? C : 0);
    double *arrays[4], *side_arrays[2][4] = {{NULL}};
    make_arrays(&in, &d, C, mc, arrays);
    d.side_count = 1 + small(&in, 2, 0);
    int pca_index[2][4];
    for (int s = 0; s < d.side_count; s++) make_side(&in, &d.sides[s], s, mc, pca_index[s], side_arrays[s]);
    if (C > 0) round_trip(&d);
    for (int k = 0; k < 4; k++) free(arrays[k]);
    for (int s = 0; s < 2; s++)
        for (int k = 0; k < 4; k++) free(side_arrays[s][k]);
    return 0;
}
