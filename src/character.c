/* A walking character: per frame, the phase advances by dt / T(slope) and the pose is the own
 * level walk plus slope x D at the reference time the own frame stands for. No allocation and
 * no locks after create. */
#include <math.h>
#include <string.h>

#include <cglm/cglm.h>

#include "allocator.h"
#include "walk_internal.h"


/* The side a slope uses (downhill below 0), or NULL when the model lacks it. */
static const sw_model_side *side_of(const sw_model *model, float slope) {
    int want = slope < 0.0f ? 1 : 0;
    for (int i = 0; i < model->side_count; i++)
        if (model->sides[i].side == want) return &model->sides[i];
    return NULL;
}

/* T(slope) / T_own = T_line(slope) / T_line(0), kept within [1/4, 4] so an extrapolated line
 * can never stop or reverse the cycle. */
static double duration_ratio(const sw_model *model, float slope) {
    const sw_model_side *side = side_of(model, slope);
    if (!side || slope == 0.0f) return 1.0;
    double ratio = (side->cycle_intercept + side->cycle_slope * (double)slope) / side->cycle_intercept;
    return ratio < 0.25 ? 0.25 : ratio > 4.0 ? 4.0 : ratio;
}

/* A character's block (sw__layout): the struct, then the limits (lo and hi, C each) when asked,
 * then its own walk when it binds one. With memory NULL it only measures; else the character
 * stands at memory and its limits are pointed into the block, and *out_walk gets where its own
 * walk goes (NULL without one). Returns the block's size. */
static size_t character_layout(const sw_model *model, const sw_character_desc *desc, void *memory,
                               sw_walk **out_walk) {
    const size_t c = (size_t)model->info.channel_count;
    sw__layout l = {memory, 0};
    sw_character *ch = sw__layout_take(&l, sizeof(sw_character));
    float *limits = desc->limits ? sw__layout_take(&l, 2 * c * sizeof(float)) : NULL;
    sw_walk *walk = desc->cycle ? sw__layout_take(&l, sw__walk_size(model, desc->frame_count)) : NULL;
    if (ch && limits) {
        ch->lo = limits;
        ch->hi = limits + c;
    }
    if (out_walk) *out_walk = walk;
    return l.size;
}

sw_result sw_character_create(const sw_model *model, const sw_character_desc *desc, sw_character **out) {
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    *out = NULL;
    if (!model || !desc || (!desc->walk) == (!desc->cycle)) return SW_ERROR_INVALID_ARGUMENT;
    if (desc->walk && desc->walk->model != model) return SW_ERROR_INVALID_ARGUMENT;
    if (!isfinite(desc->smoothing_time) || desc->smoothing_time < 0.0f || desc->smoothing_time > 60.0f ||
        !isfinite(desc->extrapolation) || (desc->extrapolation != 0.0f && desc->extrapolation < 1.0f) ||
        desc->extrapolation > 100.0f || !isfinite(desc->limit_margin) || desc->limit_margin < 0.0f ||
        !isfinite(desc->start_phase) || desc->start_phase < 0.0f || desc->start_phase >= 1.0f ||
        !isfinite(desc->start_slope) || !desc->allocator.alloc != !desc->allocator.free)
        return SW_ERROR_INVALID_ARGUMENT;
    sw_walk_desc wd = {desc->cycle, desc->frame_count, desc->frame_rate, desc->ground_speed, desc->allocator};
    if (desc->cycle) {
        sw_result r = sw__walk_check_desc(model, &wd);
        if (r != SW_OK) return r;
    }
    const int C = model->info.channel_count;
    sw_allocator a = sw__allocator_or_default(desc->allocator);
    size_t size = character_layout(model, desc, NULL, NULL);
    void *block = a.alloc(size, a.user);
    if (!block) return SW_ERROR_OUT_OF_MEMORY;
    memset(block, 0, size);
    sw_character *ch = block;
    sw_walk *walk;
    character_layout(model, desc, block, &walk);
    if (walk) {
        walk->allocator = a;
        sw_result r = sw__walk_bind(model, &wd, walk);
        if (r != SW_OK) {
            a.free(block, a.user);
            return r;
        }
        ch->walk = walk;
    } else {
        ch->walk = desc->walk;
    }
    ch->allocator = a;
    ch->model = model;
    ch->smoothing_time = desc->smoothing_time;
    ch->limits = desc->limits;
    double factor = desc->extrapolation > 0.0f ? (double)desc->extrapolation : 1.5;
    const sw_model_info *info = &model->info;
    ch->slope_max = model->has_side[0] && info->parameter_max > 0 ? (float)(factor * info->parameter_max) : 0.0f;
    ch->slope_min = model->has_side[1] && info->parameter_min < 0 ? (float)(factor * info->parameter_min) : 0.0f;
    if (desc->limits) {
        float margin = desc->limit_margin > 0.0f ? desc->limit_margin : 10.0f;
        for (int c = 0; c < C; c++) {
            float lo = fminf(model->ranges[2 * c], ch->walk->own_range[2 * c]);
            float hi = fmaxf(model->ranges[2 * c + 1], ch->walk->own_range[2 * c + 1]);
            ch->lo[c] = lo - margin;
            ch->hi[c] = hi + margin;
        }
    }
    ch->phase = desc->start_phase;
    float start = desc->start_slope;
    ch->clamped = start > ch->slope_max || start < ch->slope_min;
    ch->requested = start;
    ch->slope = fminf(fmaxf(start, ch->slope_min), ch->slope_max);
    *out = ch;
    return SW_OK;
}

void sw_character_destroy(sw_character *ch) {
    if (ch) ch->allocator.free(ch, ch->allocator.user);
}

void sw_character_update(sw_character *ch, float dt, float slope) {
    if (!ch) return;
    if (isfinite(slope)) ch->requested = slope;
    float target = ch->requested;
    ch->clamped = target > ch->slope_max || target < ch->slope_min;
    target = fminf(fmaxf(target, ch->slope_min), ch->slope_max);
    if (ch->smoothing_time <= 0.0f) ch->slope = target; /* unsmoothed: applies even when paused */
    if (!(dt > 0.0f) || !isfinite(dt)) return;
    if (ch->smoothing_time > 0.0f) {
        /* Critically damped spring toward the target, integrated exactly for a constant
         * target over dt (the Pade form of exp(-w dt), Game Programming Gems 4, 1.10): no
         * overshoot, stable for any dt. */
        float omega = 2.0f / ch->smoothing_time, x = omega * dt;
        float decay = 1.0f / (1.0f + x + 0.48f * x * x + 0.235f * x * x * x);
        float change = ch->slope - target;
        float temp = (ch->slope_velocity + omega * change) * dt;
        ch->slope_velocity = (ch->slope_velocity - omega * temp) * decay;
        ch->slope = target + (change + temp) * decay;
        if (!isfinite(ch->slope)) { /* cannot happen for finite inputs; never let it out */
            ch->slope = target;
            ch->slope_velocity = 0.0f;
        }
    }
    double period = ch->walk->duration * duration_ratio(ch->model, ch->slope);
    ch->phase += (double)dt / period;
    ch->phase -= floor(ch->phase);
    if (!(ch->phase >= 0.0 && ch->phase < 1.0)) ch->phase = 0.0;
}

/* The reference time (0..M-1) that own frame time t (0..N-1) stands for: tau^-1(t), starting
 * from the precomputed index of floor(t). */
static double reference_time(const sw_walk *w, double t, int i) {
    int m = w->ref_at[i];
    const double *tau = w->tau;
    while (m + 1 < w->ref_frames - 1 && tau[m + 1] <= t) m++;
    double span = tau[m + 1] - tau[m];
    double r = (double)m + (t - tau[m]) / span;
    return r < 0.0 ? 0.0 : r > (double)(w->ref_frames - 1) ? (double)(w->ref_frames - 1) : r;
}

void sw_character_pose(const sw_character *ch, float *out) {
    if (!ch || !out) return;
    const sw_walk *w = ch->walk;
    const int C = w->channels, N = w->frames;
    double t = ch->phase * (double)(N - 1);
    int i = (int)t;
    if (i > N - 2) i = N - 2;
    float f = (float)(t - (double)i);
    const float *a = w->own + (size_t)i * (size_t)C, *b = a + C;
    float slope = ch->slope;
    const float *dir = slope > 0.0f ? ch->model->direction[0] : slope < 0.0f ? ch->model->direction[1] : NULL;
    if (!dir) {
        for (int c = 0; c < C; c++) out[c] = a[c] + f * (b[c] - a[c]);
    } else {
        double r = reference_time(w, t, i);
        int m = (int)r;
        if (m > w->ref_frames - 2) m = w->ref_frames - 2;
        float g = (float)(r - (double)m);
        const float *da = dir + (size_t)m * (size_t)C, *db = da + C;
        for (int c = 0; c < C; c++) {
            float own = a[c] + f * (b[c] - a[c]);
            float delta = da[c] + g * (db[c] - da[c]);
            out[c] = own + slope * delta;
        }
    }
    if (ch->limits)
        for (int c = 0; c < C; c++) out[c] = fminf(fmaxf(out[c], ch->lo[c]), ch->hi[c]);
}

/* sin and cos of n half-angles given in degrees, to about 1e-7: Cody-Waite reduction to
 * [-pi/4, pi/4] and the Cephes minimax polynomials, branch-free so the loop vectorises. libm's
 * sinf and cosf, two calls per rotation channel, were most of a quaternion pose. Beyond
 * |x| = 8192 rad the reduction loses digits; such angles go through libm. */
static void half_angle_sincos(const float *deg, int n, float *out_s, float *out_c) {
    for (int i = 0; i < n; i++) {
        float x = deg[i] * 0.0087266462599716f; /* degrees to radians, halved */
        float q = x * 0.63661977236758134f;     /* x / (pi / 2), rounded by a cast */
        int quadrant = (int)(q + (q >= 0.0f ? 0.5f : -0.5f));
        float j = (float)quadrant;
        float y = ((x - j * 1.5703125f) - j * 4.837512969970703125e-4f) - j * 7.54978995489188216e-8f;
        float z = y * y;
        float s = y + y * z * (-1.6666654611e-1f + z * (8.3321608736e-3f + z * -1.9515295891e-4f));
        float c = 1.0f - 0.5f * z + z * z * (4.166664568298827e-2f + z * (-1.388731625493765e-3f + z * 2.443315711809948e-5f));
        int odd = quadrant & 1;
        float ss = odd ? c : s, cc = odd ? s : c;
        out_s[i] = (quadrant & 2) ? -ss : ss;
        out_c[i] = ((quadrant + 1) & 2) ? -cc : cc;
    }
    for (int i = 0; i < n; i++)
        if (!(fabsf(deg[i]) <= 8192.0f / 0.0087266462599716f)) {
            float x = deg[i] * 0.0087266462599716f;
            out_s[i] = sinf(x);
            out_c[i] = cosf(x);
        }
}

void sw_character_pose_quat(const sw_character *ch, float *scratch, versor *out_rotations, vec3 out_root_position) {
    if (!ch || !scratch || !out_rotations || !out_root_position) return;
    sw_character_pose(ch, scratch);
    const sw_model *model = ch->model;
    const int C = model->info.channel_count;
    glm_vec3_zero(out_root_position);
    /* The half-angle sines and cosines in blocks, then each joint's product R = R1 R2 R3 in
     * listed order (as the forward kinematics composes it), kept in locals. */
    enum { BLOCK = 96 };
    float sn[BLOCK], cs[BLOCK];
    int block_start = 0, block_end = 0;
    for (int j = 0; j < model->info.joint_count; j++) {
        const sw_model_joint *joint = &model->joints[j];
        if (joint->first_channel + joint->channel_count > block_end) {
            block_start = joint->first_channel;
            block_end = block_start + BLOCK < C ? block_start + BLOCK : C;
            half_angle_sincos(scratch + block_start, block_end - block_start, sn, cs);
        }
        float x = 0.0f, y = 0.0f, z = 0.0f, w = 1.0f;
        for (int k = 0; k < joint->channel_count; k++) {
            int c = joint->first_channel + k, type = joint->channels[k];
            if (type < 3) {
                if (j == 0) out_root_position[type] = scratch[c];
                continue;
            }
            float s = sn[c - block_start], o = cs[c - block_start], nx, ny, nz, nw;
            /* (x, y, z, w) * (s e_axis, o), Hamilton product, cglm's (x, y, z, w) order */
            if (type == 3) {
                nx = w * s + x * o, ny = y * o + z * s, nz = z * o - y * s, nw = w * o - x * s;
            } else if (type == 4) {
                nx = x * o - z * s, ny = w * s + y * o, nz = x * s + z * o, nw = w * o - y * s;
            } else {
                nx = x * o + y * s, ny = y * o - x * s, nz = w * s + z * o, nw = w * o - z * s;
            }
            x = nx, y = ny, z = nz, w = nw;
        }
        out_rotations[j][0] = x;
        out_rotations[j][1] = y;
        out_rotations[j][2] = z;
        out_rotations[j][3] = w;
    }
}

void sw_character_get_state(const sw_character *ch, sw_character_state *out) {
    if (!out) return;
    if (!ch) {
        memset(out, 0, sizeof *out);
        return;
    }
    double ratio = duration_ratio(ch->model, ch->slope);
    /* Within 3e-8 of 1 the double phase rounds up to 1.0f: keep the float in [0, 1). */
    float phase = (float)ch->phase;
    out->phase = phase < 1.0f ? phase : nextafterf(1.0f, 0.0f);
    out->slope = ch->slope;
    out->cycle_duration = (float)(ch->walk->duration * ratio);
    out->root_speed = (float)((double)ch->walk->ground_speed / ratio);
    out->clamped = ch->clamped;
}

sw_result sw_pose_job_validate(const sw_pose_job *job) {
    if (!job || job->count < 0 || (job->count > 0 && !job->characters)) return SW_ERROR_INVALID_ARGUMENT;
    if (!isfinite(job->dt)) return SW_ERROR_INVALID_ARGUMENT;
    if (job->count == 0) return SW_OK;
    const sw_model *model = job->characters[0] ? job->characters[0]->model : NULL;
    if (!model) return SW_ERROR_INVALID_ARGUMENT;
    if (job->out_channels && job->stride < model->info.channel_count) return SW_ERROR_INVALID_ARGUMENT;
    for (int i = 0; i < job->count; i++)
        if (!job->characters[i] || job->characters[i]->model != model) return SW_ERROR_INVALID_ARGUMENT;
    return SW_OK;
}

sw_result sw_pose_job_run(const sw_pose_job *job) {
    sw_result r = sw_pose_job_validate(job);
    if (r != SW_OK) return r;
    for (int i = 0; i < job->count; i++) {
        sw_character *ch = job->characters[i];
        sw_character_update(ch, job->dt, job->slopes ? job->slopes[i] : ch->requested);
        if (job->out_channels) sw_character_pose(ch, job->out_channels + (size_t)i * (size_t)job->stride);
    }
    return SW_OK;
}
