/* Binding a character's level cycle to a model: the fit's registration onto the model's
 * reference (docs/alignment.md), done once, so that every frame only interpolates. */
#include <math.h>
#include <stdlib.h>

#include "allocator.h"
#include "angle.h"
#include "desc.h"
#include "dtw_core.h"
#include "loop.h"
#include "registration.h"
#include "walk_internal.h"

/* A walk's block (sw__layout): the struct, then own padded ((N + 2) x C), tau (M), ref_time
 * and ref_rate (N each), own_range (C x 2), offsets (J x 3). With memory NULL it only measures; else the walk
 * stands at memory and its arrays are pointed into the block. Returns the block's size. */
static size_t walk_layout(const sw_model *model, int frames, void *memory) {
    size_t n = (size_t)frames, c = (size_t)model->info.channel_count, m = (size_t)model->info.frame_count;
    sw__layout l = {memory, 0};
    sw_walk *walk = sw__layout_take(&l, sizeof(sw_walk));
    float *own_padded = sw__layout_take(&l, (n + 2) * c * sizeof(float));
    double *tau = sw__layout_take(&l, m * sizeof(double));
    float *ref_time = sw__layout_take(&l, n * sizeof(float));
    float *ref_rate = sw__layout_take(&l, n * sizeof(float));
    float *own_range = sw__layout_take(&l, 2 * c * sizeof(float));
    float *offsets = sw__layout_take(&l, 3 * (size_t)model->info.joint_count * sizeof(float));
    if (walk) {
        walk->offsets = offsets;
        walk->own_padded = own_padded;
        walk->own = own_padded + c;
        walk->tau = tau;
        walk->ref_time = ref_time;
        walk->ref_rate = ref_rate;
        walk->own_range = own_range;
    }
    return l.size;
}

size_t sw__walk_size(const sw_model *model, int frames) { return walk_layout(model, frames, NULL); }

/* The binding's scratch block (sw__layout): the registration's work (src/registration.c),
 * the reference and the own cycle in double ((M + N) x C), the weights (C) and the events'
 * signal (N). With memory NULL it only measures. Returns the block's size. */
typedef struct bind_scratch {
    void *work;
    double *ref, *own, *weights, *signal;
} bind_scratch;

static size_t scratch_layout(int M, int N, int C, size_t work, void *memory, bind_scratch *out) {
    size_t m = (size_t)M, n = (size_t)N, c = (size_t)C;
    sw__layout l = {memory, 0};
    out->work = sw__layout_take(&l, work);
    out->ref = sw__layout_take(&l, (m + n) * c * sizeof(double));
    out->own = out->ref ? out->ref + m * c : NULL;
    out->weights = sw__layout_take(&l, c * sizeof(double));
    out->signal = sw__layout_take(&l, n * sizeof(double));
    return l.size;
}

/* The model's registration problem (the reference and weights set at binding). */
static sw__registration registration_of(const sw_model *model) {
    const sw_model_info *info = &model->info;
    const sw_model_alignment *al = &model->alignment;
    sw__registration reg = {al->method,         NULL, info->frame_count,     info->channel_count,
                            NULL,               model->reference_events, info->dtw_band, info->dtw_slope_factor,
                            info->dtw_max_run,  al->events_band,         al->events_smoothing};
    return reg;
}

/* The alignment's scratch size for N own frames. */
typedef struct scratch_plan {
    size_t work, total;
} scratch_plan;

static int plan_scratch(const sw_model *model, int N, scratch_plan *out) {
    const int C = model->info.channel_count, M = model->info.frame_count;
    int W = 0;
    for (int c = 0; c < C; c++) W += model->weights[c] > 0.0f;
    sw__registration reg = registration_of(model);
    out->work = sw__registration_work_size(&reg, N, W);
    if (out->work == 0) return 0; /* the run limit cannot stretch M onto N frames */
    bind_scratch unused;
    out->total = scratch_layout(M, N, C, out->work, NULL, &unused);
    return 1;
}

int sw__walk_scratch_size(const sw_model *model, int frames, size_t *out) {
    scratch_plan plan;
    if (!plan_scratch(model, frames, &plan)) return 0;
    *out = plan.total;
    return 1;
}

sw_result sw__walk_read_desc(const sw_model *model, const sw_walk_desc *desc, sw_walk_desc *out) {
    if (!model || !desc || !sw__desc_read(out, desc, sizeof(sw__walk_desc_0_2), sizeof *out) || !out->cycle)
        return SW_ERROR_INVALID_ARGUMENT;
    /* The layout first: nothing of the cycle is read until its row length is the model's. */
    sw_layout layout;
    if (out->layout && !SW__DESC_READ(&layout, out->layout)) return SW_ERROR_INVALID_ARGUMENT;
    sw_result r = sw__layout_compare(model, out->channel_count, out->layout ? &layout : NULL, NULL);
    if (r != SW_OK) return r;
    if (out->frame_count < 3 || out->frame_count > SW_WALK_MAX_FRAMES) return SW_ERROR_INVALID_ARGUMENT;
    if (!(out->frame_rate > 0.0f && out->frame_rate <= 10000.0f)) return SW_ERROR_INVALID_ARGUMENT;
    /* a tiny rate (a denormal passes the test above) would make T_own, and so the state's
     * cycle duration, overflow a float */
    if ((double)(out->frame_count - 1) / (double)out->frame_rate > (double)SW_WALK_MAX_DURATION) return SW_ERROR_INVALID_ARGUMENT;
    if (!(out->ground_speed >= 0.0f && out->ground_speed <= SW_WALK_MAX_VALUE)) return SW_ERROR_INVALID_ARGUMENT;
    if (!out->allocator.alloc != !out->allocator.free) return SW_ERROR_INVALID_ARGUMENT;
    const int J = model->info.joint_count;
    if (out->right_foot < 0 || out->right_foot >= J || out->left_foot < 0 || out->left_foot >= J ||
        (out->right_foot && out->right_foot == out->left_foot))
        return SW_ERROR_INVALID_ARGUMENT;
    size_t scratch;
    if (!sw__walk_scratch_size(model, out->frame_count, &scratch)) return SW_ERROR_INVALID_ARGUMENT;
    if (out->events) {
        const sw_gait_events *e = out->events;
        if (!isfinite(e->right_heel_strike) || !isfinite(e->left_toe_off) || !isfinite(e->left_heel_strike) ||
            !isfinite(e->right_toe_off))
            return SW_ERROR_NON_FINITE;
        if (e->right_heel_strike != 0.0f) return SW_ERROR_INVALID_ARGUMENT;
    }
    return SW_OK;
}

sw_result sw__walk_check_values(const sw_model *model, const sw_walk_desc *desc) {
    size_t count = (size_t)desc->frame_count * desc->channel_count;
    for (size_t i = 0; i < count; i++) {
        if (!isfinite(desc->cycle[i])) return SW_ERROR_NON_FINITE;
        if (fabsf(desc->cycle[i]) > SW_WALK_MAX_VALUE) return SW_ERROR_INVALID_ARGUMENT; /* FLT_MAX - -FLT_MAX overflows */
    }
    const size_t J = (size_t)model->info.joint_count;
    if (desc->joint_offsets)
        for (size_t i = 0; i < 3 * J; i++) {
            if (!isfinite(desc->joint_offsets[i])) return SW_ERROR_NON_FINITE;
            if (fabsf(desc->joint_offsets[i]) > SW_WALK_MAX_VALUE) return SW_ERROR_INVALID_ARGUMENT; /* as the cycle's */
        }
    /* Feet the desc names must be legs: a knee and a hip below the root, bones with length. */
    float offsets[3 * SW_MODEL_MAX_JOINTS];
    for (size_t i = 0; i < 3 * J; i++)
        offsets[i] = desc->joint_offsets ? desc->joint_offsets[i] : (float)model->joints[i / 3].offset[i % 3];
    sw__leg leg;
    if ((desc->right_foot && !sw__leg_build(model, offsets, desc->right_foot, &leg)) ||
        (desc->left_foot && !sw__leg_build(model, offsets, desc->left_foot, &leg)))
        return SW_ERROR_INVALID_ARGUMENT;
    return SW_OK;
}

/* The own cycle's events: the desc's, else detected from the feet (models with gait events).
 * Returns SW_ERROR_GAIT_EVENTS when they are not in walking order (or cannot be found). */
static sw_result own_events(const sw_model *model, const sw_walk_desc *desc, const double *own, double *signal,
                            double out[SW__EVENT_COUNT]) {
    if (desc->events) {
        out[SW__EVENT_LEFT_TOE_OFF] = desc->events->left_toe_off;
        out[SW__EVENT_LEFT_HEEL_STRIKE] = desc->events->left_heel_strike;
        out[SW__EVENT_RIGHT_TOE_OFF] = desc->events->right_toe_off;
        return sw__gait_events_valid(out) ? SW_OK : SW_ERROR_GAIT_EVENTS;
    }
    int ok = sw__gait_events_detect(&model->chains[0], &model->chains[1], own, desc->frame_count,
                                    model->info.channel_count, signal, out);
    return ok ? SW_OK : SW_ERROR_GAIT_EVENTS;
}

/* The joint offsets and, when both feet are known, the legs with their sole's contact points
 * found on the closed cycle. */
static void bind_legs(const sw_model *model, const sw_walk_desc *desc, sw_walk *walk) {
    const size_t J = (size_t)model->info.joint_count;
    for (size_t i = 0; i < 3 * J; i++)
        walk->offsets[i] = desc->joint_offsets ? desc->joint_offsets[i] : (float)model->joints[i / 3].offset[i % 3];
    /* the desc's feet (0: none); the feet a model's ALGN section names serve its alignment only */
    const int feet[2] = {desc->right_foot, desc->left_foot};
    walk->has_legs = feet[0] > 0 && feet[1] > 0;
    for (int side = 0; side < 2 && walk->has_legs; side++) {
        walk->has_legs = sw__leg_build(model, walk->offsets, feet[side], &walk->legs[side]);
        if (walk->has_legs) sw__leg_calibrate(model, walk->offsets, walk->own, walk->frames, &walk->legs[side]);
    }
    walk->ground_scale = 1.0f;
    walk->has_contacts = 0;
    if (walk->has_legs) {
        /* each foot's stance on the level cycle (legs.h) */
        walk->has_contacts = 1;
        for (int f = 0; f < 2; f++)
            walk->has_contacts &= sw__leg_stance(model, walk->offsets, walk->own, walk->frames, &walk->legs[f],
                                                 &walk->strike[f], &walk->toe_off[f]);
        const sw__leg *leg = &walk->legs[0];
        float model_leg = 0.0f;
        for (int e = leg->knee; e <= leg->ankle; e++) {
            const double *o = model->joints[leg->joints[e]].offset;
            model_leg += (float)sqrt(o[0] * o[0] + o[1] * o[1] + o[2] * o[2]);
        }
        if (model_leg > 0.0f) walk->ground_scale = (leg->thigh + leg->shin) / model_leg;
    }
}

/* Closes the own cycle at its seam (loop.h: rotation channels to whole turns) and pads it
 * for the per-frame cubic. */
static void close_own_cycle(const sw_model *model, sw_walk *walk) {
    unsigned char angle[SW_MODEL_MAX_CHANNELS];
    for (int j = 0; j < model->info.joint_count; j++) {
        const sw_model_joint *joint = &model->joints[j];
        for (int k = 0; k < joint->channel_count; k++) angle[joint->first_channel + k] = joint->channels[k] >= 3;
    }
    sw__loop_close(walk->own, walk->frames, walk->channels, (size_t)walk->channels, angle);
    sw__loop_pad(walk->own, walk->frames, walk->channels, walk->own_padded);
}

/* Passes of the [1 2 1] / 4 kernel over the inverse time map: the DTW path moves in whole
 * steps, and its inverse sampled at the own frames has corners a frame or so apart; four
 * passes (a spread of 1.4 own frames) round them off without moving the map by more than a
 * fraction of a frame. */
enum { TIME_MAP_SMOOTHING = 4 };

/* The inverse time map at every own frame, w(n) = tau^-1(n), smoothed with its ends pinned
 * (both cycles start and end at a right-foot contact), and the slopes of the monotone cubic
 * Hermite through it: the harmonic mean of the neighbouring secants (Fritsch and Butland),
 * periodic across the seam, so w is C1 and strictly increasing and the difference vector
 * read at w(t) has no corners from the warp. */
static void inverse_time_map(sw_walk *walk) {
    const int N = walk->frames, M = walk->ref_frames;
    const double *tau = walk->tau;
    float *w = walk->ref_time, *rate = walk->ref_rate;
    for (int n = 0, m = 0; n < N; n++) {
        while (m + 1 < M - 1 && tau[m + 1] <= (double)n) m++;
        double r = (double)m + ((double)n - tau[m]) / (tau[m + 1] - tau[m]);
        w[n] = (float)(r < 0.0 ? 0.0 : r > (double)(M - 1) ? (double)(M - 1) : r);
    }
    w[0] = 0.0f;
    w[N - 1] = (float)(M - 1);
    for (int pass = 0; pass < TIME_MAP_SMOOTHING; pass++) {
        float previous = w[0];
        for (int n = 1; n < N - 1; n++) {
            float here = w[n];
            w[n] = 0.25f * (previous + 2.0f * here + w[n + 1]);
            previous = here;
        }
    }
    for (int n = 0; n < N; n++) {
        /* secants on both sides, across the seam at the ends */
        float before = n > 0 ? w[n] - w[n - 1] : w[N - 1] - w[N - 2];
        float after = n < N - 1 ? w[n + 1] - w[n] : w[1] - w[0];
        rate[n] = before > 0.0f && after > 0.0f ? 2.0f * before * after / (before + after) : 0.0f;
    }
}

sw_result sw__walk_bind(const sw_model *model, const sw_walk_desc *desc, sw_allocator a, sw_walk *walk) {
    const int N = desc->frame_count, C = model->info.channel_count, M = model->info.frame_count;
    walk_layout(model, N, walk);
    walk->model = model;
    walk->frames = N;
    walk->channels = C;
    walk->ref_frames = M;
    walk->duration = (double)(N - 1) / (double)desc->frame_rate;
    walk->ground_speed = desc->ground_speed;
    for (size_t i = 0; i < (size_t)N * (size_t)C; i++) walk->own[i] = desc->cycle[i];
    close_own_cycle(model, walk);
    bind_legs(model, desc, walk);
    for (int c = 0; c < C; c++) {
        float lo = INFINITY, hi = -INFINITY;
        for (int f = 0; f < N; f++) {
            float v = walk->own[(size_t)f * (size_t)C + (size_t)c];
            lo = v < lo ? v : lo;
            hi = v > hi ? v : hi;
        }
        walk->own_range[2 * c] = lo;
        walk->own_range[2 * c + 1] = hi;
    }

    /* The alignment, in double as in the fit, on copies put on the reference's branch. */
    scratch_plan plan;
    if (!plan_scratch(model, N, &plan)) return SW_ERROR_INVALID_ARGUMENT; /* checked with the desc */
    void *s = a.alloc(plan.total, a.user);
    if (!s) return SW_ERROR_OUT_OF_MEMORY;
    bind_scratch sc;
    scratch_layout(M, N, C, plan.work, s, &sc);
    double *ref = sc.ref, *own = sc.own, *weights = sc.weights;
    sw__registration reg = registration_of(model);
    reg.ref = ref;
    reg.weights = weights;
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
            /* the fit's rule (shared/angle.h): plain differences to the reference are then meaningful */
            sw__angles_to_branch(own + c, N, (size_t)C, mean / M);
        }
    }
    /* The events: a desc's must be valid for any model; detected ones only where the model
     * aligns on them (DTW and time normalisation bind a cycle without events). */
    sw_result r = SW_OK;
    walk->has_events = model->alignment.has_gait_events;
    if (walk->has_events) {
        r = own_events(model, desc, own, sc.signal, walk->events);
        for (int k = 0; k < SW__EVENT_COUNT; k++) walk->reference_events[k] = model->reference_events[k];
        int needs_events = reg.method == SW__ALIGN_EVENTS || reg.method == SW__ALIGN_EVENTS_DTW;
        if (r != SW_OK && !desc->events && !needs_events) {
            walk->has_events = 0;
            r = SW_OK;
        }
    } else if (desc->events) {
        double given[SW__EVENT_COUNT];
        r = own_events(model, desc, own, sc.signal, given);
    }
    double cost = 0.0;
    if (r == SW_OK) {
        int status = sw__register(&reg, own, N, walk->events, sc.work, walk->tau, &cost);
        if (status != SW__DTW_OK) r = status == SW__DTW_OVERFLOW ? SW_ERROR_NON_FINITE : SW_ERROR_INVALID_ARGUMENT;
    }
    a.free(s, a.user);
    if (r != SW_OK) return r;
    walk->dtw_cost = cost;
    inverse_time_map(walk);
    return SW_OK;
}

sw_result sw_walk_create(const sw_model *model, const sw_walk_desc *desc, sw_walk **out) {
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    *out = NULL;
    sw_walk_desc d;
    sw_result r = sw__walk_read_desc(model, desc, &d);
    if (r == SW_OK) r = sw__walk_check_values(model, &d);
    if (r != SW_OK) return r;
    sw_allocator a = sw__allocator_or_default(d.allocator);
    void *block = a.alloc(sw__walk_size(model, d.frame_count), a.user);
    if (!block) return SW_ERROR_OUT_OF_MEMORY;
    sw_walk *walk = block;
    walk->allocator = a;
    r = sw__walk_bind(model, &d, a, walk);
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

const float *sw_walk_cycle(const sw_walk *walk) { return walk ? walk->own : NULL; }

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

sw_result sw_walk_get_events(const sw_walk *walk, sw_walk_events *out) {
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    *out = (sw_walk_events){0};
    if (!walk) return SW_ERROR_INVALID_ARGUMENT;
    out->has_events = walk->has_events;
    if (walk->has_events) {
        out->events = (sw_gait_events){0.0f, (float)walk->events[SW__EVENT_LEFT_TOE_OFF],
                                       (float)walk->events[SW__EVENT_LEFT_HEEL_STRIKE],
                                       (float)walk->events[SW__EVENT_RIGHT_TOE_OFF]};
        out->reference_events = (sw_gait_events){0.0f, (float)walk->reference_events[SW__EVENT_LEFT_TOE_OFF],
                                                 (float)walk->reference_events[SW__EVENT_LEFT_HEEL_STRIKE],
                                                 (float)walk->reference_events[SW__EVENT_RIGHT_TOE_OFF]};
    }
    return SW_OK;
}
