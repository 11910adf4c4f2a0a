/* Binding a character's level cycle to a model: the fit's DTW onto the model's reference,
 * done once, so that every frame only interpolates. */
#include <math.h>
#include <stdlib.h>

#include "allocator.h"
#include "desc.h"
#include "dtw_core.h"
#include "walk_internal.h"

size_t sw__walk_size(const sw_model *model, int frames) {
    size_t n = (size_t)frames, c = (size_t)model->info.channel_count, m = (size_t)model->info.frame_count;
    return sw__align16(sizeof(sw_walk)) + sw__align16(n * c * sizeof(float)) + sw__align16(m * sizeof(double)) +
           sw__align16(n * sizeof(int)) + sw__align16(2 * c * sizeof(float));
}

/* The alignment's scratch block for N own frames: the DTW's work area, then double copies of
 * both cycles, the weights, the warp path and the per-frame match bounds. */
typedef struct scratch_plan {
    sw__dtw_limits limits;
    size_t work, total;
} scratch_plan;

static int plan_scratch(const sw_model *model, int N, scratch_plan *out) {
    const int C = model->info.channel_count, M = model->info.frame_count;
    if (!sw__dtw_limits_resolve(M, N, model->info.dtw_band, model->info.dtw_slope_factor, model->info.dtw_max_run,
                                &out->limits))
        return 0; /* the run limit cannot stretch M onto N frames */
    int W = 0;
    for (int c = 0; c < C; c++) W += model->weights[c] > 0.0f;
    out->work = sw__dtw_work_size(M, N, W, &out->limits);
    out->total = sw__align16(out->work) + sw__align16((size_t)(M + N) * (size_t)C * sizeof(double)) +
                 sw__align16((size_t)C * sizeof(double)) + sw__align16(2 * ((size_t)M + (size_t)N) * sizeof(int)) +
                 sw__align16(2 * (size_t)M * sizeof(int));
    return 1;
}

int sw__walk_scratch_size(const sw_model *model, int frames, size_t *out) {
    scratch_plan plan;
    if (!plan_scratch(model, frames, &plan)) return 0;
    *out = plan.total;
    return 1;
}

sw_result sw__walk_read_desc(const sw_model *model, const sw_walk_desc *desc, sw_walk_desc *out) {
    if (!model || !desc || !SW__DESC_READ(out, desc) || !out->cycle) return SW_ERROR_INVALID_ARGUMENT;
    /* The layout first: nothing of the cycle is read until its row length is the model's. */
    sw_layout layout;
    if (out->layout && !SW__DESC_READ(&layout, out->layout)) return SW_ERROR_INVALID_ARGUMENT;
    sw_result r = sw__layout_compare(model, out->channel_count, out->layout ? &layout : NULL, NULL);
    if (r != SW_OK) return r;
    if (out->frame_count < 3 || out->frame_count > SW_WALK_MAX_FRAMES) return SW_ERROR_INVALID_ARGUMENT;
    if (!(out->frame_rate > 0.0f && out->frame_rate <= 10000.0f)) return SW_ERROR_INVALID_ARGUMENT;
    if (!isfinite(out->ground_speed) || out->ground_speed < 0.0f) return SW_ERROR_INVALID_ARGUMENT;
    if (!out->allocator.alloc != !out->allocator.free) return SW_ERROR_INVALID_ARGUMENT;
    size_t scratch;
    if (!sw__walk_scratch_size(model, out->frame_count, &scratch)) return SW_ERROR_INVALID_ARGUMENT;
    return SW_OK;
}

sw_result sw__walk_check_values(const sw_walk_desc *desc) {
    size_t count = (size_t)desc->frame_count * desc->channel_count;
    for (size_t i = 0; i < count; i++)
        if (!isfinite(desc->cycle[i])) return SW_ERROR_NON_FINITE;
    return SW_OK;
}

/* Unwraps a rotation channel in time and shifts it by a multiple of 360 so its mean lies
 * within 180 of `target` (the reference's mean): plain differences are then meaningful. */
static void to_branch(double *x, int frames, int stride, double target) {
    for (int f = 1; f < frames; f++) {
        double d = x[(size_t)f * (size_t)stride] - x[(size_t)(f - 1) * (size_t)stride];
        x[(size_t)f * (size_t)stride] -= 360.0 * floor((d + 180.0) / 360.0);
    }
    double mean = 0.0;
    for (int f = 0; f < frames; f++) mean += x[(size_t)f * (size_t)stride];
    mean /= frames;
    double shift = 360.0 * floor((target - mean + 180.0) / 360.0);
    for (int f = 0; f < frames; f++) x[(size_t)f * (size_t)stride] += shift;
}

sw_result sw__walk_bind(const sw_model *model, const sw_walk_desc *desc, sw_allocator a, sw_walk *walk, void *memory) {
    const int N = desc->frame_count, C = model->info.channel_count, M = model->info.frame_count;
    unsigned char *p = memory;
    size_t at = sw__align16(sizeof(sw_walk));
    walk->model = model;
    walk->frames = N;
    walk->channels = C;
    walk->ref_frames = M;
    walk->duration = (double)(N - 1) / (double)desc->frame_rate;
    walk->ground_speed = desc->ground_speed;
    walk->own = (float *)(void *)(p + at);
    at += sw__align16((size_t)N * (size_t)C * sizeof(float));
    walk->tau = (double *)(void *)(p + at);
    at += sw__align16((size_t)M * sizeof(double));
    walk->ref_at = (int *)(void *)(p + at);
    at += sw__align16((size_t)N * sizeof(int));
    walk->own_range = (float *)(void *)(p + at);
    for (size_t i = 0; i < (size_t)N * (size_t)C; i++) walk->own[i] = desc->cycle[i];
    for (int c = 0; c < C; c++) {
        float lo = INFINITY, hi = -INFINITY;
        for (int f = 0; f < N; f++) {
            float v = desc->cycle[(size_t)f * (size_t)C + (size_t)c];
            lo = v < lo ? v : lo;
            hi = v > hi ? v : hi;
        }
        walk->own_range[2 * c] = lo;
        walk->own_range[2 * c + 1] = hi;
    }

    /* The alignment, in double as in the fit, on copies put on the reference's branch. */
    scratch_plan plan;
    if (!plan_scratch(model, N, &plan)) return SW_ERROR_INVALID_ARGUMENT; /* checked with the desc */
    size_t work = plan.work, scratch = plan.total;
    unsigned char *s = a.alloc(scratch, a.user);
    if (!s) return SW_ERROR_OUT_OF_MEMORY;
    size_t sat = sw__align16(work);
    double *ref = (double *)(void *)(s + sat), *own = ref + (size_t)M * (size_t)C;
    sat += sw__align16((size_t)(M + N) * (size_t)C * sizeof(double));
    double *weights = (double *)(void *)(s + sat);
    sat += sw__align16((size_t)C * sizeof(double));
    int *path = (int *)(void *)(s + sat);
    sat += sw__align16(2 * ((size_t)M + (size_t)N) * sizeof(int));
    int *lo_n = (int *)(void *)(s + sat), *hi_n = lo_n + M;
    for (size_t i = 0; i < (size_t)M * (size_t)C; i++) ref[i] = model->reference[i];
    for (size_t i = 0; i < (size_t)N * (size_t)C; i++) own[i] = desc->cycle[i];
    for (int c = 0; c < C; c++) weights[c] = model->weights[c];
    for (int j = 0; j < model->info.joint_count; j++) {
        const sw_model_joint *joint = &model->joints[j];
        for (int k = 0; k < joint->channel_count; k++) {
            if (joint->channels[k] < 3) continue; /* positions stay as they are */
            int c = joint->first_channel + k;
            double mean = 0.0;
            for (int m = 0; m < M; m++) mean += ref[(size_t)m * (size_t)C + (size_t)c];
            to_branch(own + c, N, C, mean / M);
        }
    }
    int length = 0;
    double total = 0.0;
    int status = sw__dtw_core(ref, M, own, N, C, weights, &plan.limits, s, path, &length, walk->tau, lo_n, hi_n, &total);
    a.free(s, a.user);
    if (status != SW__DTW_OK) return status == SW__DTW_OVERFLOW ? SW_ERROR_NON_FINITE : SW_ERROR_INVALID_ARGUMENT;
    walk->dtw_cost = total / (double)(M + N - 1);
    /* Where the inverse map starts for each own frame: a per-frame look-up then moves at most
     * a step or two instead of searching. */
    for (int n = 0, m = 0; n < N; n++) {
        while (m + 1 < M - 1 && walk->tau[m + 1] <= (double)n) m++;
        walk->ref_at[n] = m;
    }
    return SW_OK;
}

sw_result sw_walk_create(const sw_model *model, const sw_walk_desc *desc, sw_walk **out) {
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    *out = NULL;
    sw_walk_desc d;
    sw_result r = sw__walk_read_desc(model, desc, &d);
    if (r == SW_OK) r = sw__walk_check_values(&d);
    if (r != SW_OK) return r;
    sw_allocator a = sw__allocator_or_default(d.allocator);
    void *block = a.alloc(sw__walk_size(model, d.frame_count), a.user);
    if (!block) return SW_ERROR_OUT_OF_MEMORY;
    sw_walk *walk = block;
    walk->allocator = a;
    r = sw__walk_bind(model, &d, a, walk, block);
    if (r != SW_OK) {
        a.free(block, a.user);
        return r;
    }
    *out = walk;
    return SW_OK;
}

sw_result sw_walk_memory_size(const sw_model *model, int frame_count, size_t *out_bytes, size_t *out_scratch_bytes) {
    size_t scratch;
    if (!model || frame_count < 3 || frame_count > SW_WALK_MAX_FRAMES ||
        !sw__walk_scratch_size(model, frame_count, &scratch))
        return SW_ERROR_INVALID_ARGUMENT;
    if (out_bytes) *out_bytes = sw__walk_size(model, frame_count);
    if (out_scratch_bytes) *out_scratch_bytes = scratch;
    return SW_OK;
}

void sw_walk_destroy(sw_walk *walk) {
    if (walk) walk->allocator.free(walk, walk->allocator.user);
}

sw_result sw_walk_get_info(const sw_walk *walk, sw_walk_info *out) {
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    if (!walk) {
        *out = (sw_walk_info){0};
        return SW_ERROR_INVALID_ARGUMENT;
    }
    out->frame_count = walk->frames;
    out->duration = walk->duration;
    out->dtw_cost = walk->dtw_cost;
    out->time_map = walk->tau;
    return SW_OK;
}
