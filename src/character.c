/* A walking character: per frame, the phase advances by dt / T(slope) and the pose is the own
 * level walk plus slope x D at the reference time the own frame stands for. No allocation and
 * no locks after create. */
#include <math.h>
#include <string.h>

#include "allocator.h"
#include "desc.h"
#include "loop.h"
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

/* stride(slope) / stride(0) from the model's stride line, kept within [1/4, 4] as the
 * duration ratio is; 1 where the model carries no stride line. */
static double stride_ratio(const sw_model *model, float slope) {
    const sw__gait_lines *g = &model->gait[slope < 0.0f ? 1 : 0];
    if (!g->known || slope == 0.0f) return 1.0;
    double ratio = (g->lines.stride_intercept + g->lines.stride_slope * (double)slope) / g->lines.stride_intercept;
    return ratio < 0.25 ? 0.25 : ratio > 4.0 ? 4.0 : ratio;
}

/* Reads and checks a character desc under the growth rule: *out the caller's desc, *bind its
 * binding desc when it binds one (the cycle's values not yet read). */
static sw_result read_desc(const sw_model *model, const sw_character_desc *desc, sw_character_desc *out,
                           sw_walk_desc *bind) {
    if (!model || !desc || !SW__DESC_READ(out, desc)) return SW_ERROR_INVALID_ARGUMENT;
    if ((!out->walk) == (!out->bind)) return SW_ERROR_INVALID_ARGUMENT;
    if (out->walk && out->walk->model != model) return SW_ERROR_INVALID_ARGUMENT;
    int margin_ok = out->limit_margin == SW_LIMIT_MARGIN_NONE || (isfinite(out->limit_margin) && out->limit_margin >= 0.0f);
    if (!isfinite(out->smoothing_time) || out->smoothing_time < 0.0f || out->smoothing_time > 60.0f ||
        !isfinite(out->extrapolation) || (out->extrapolation != 0.0f && out->extrapolation < 1.0f) ||
        out->extrapolation > 100.0f || !margin_ok || !isfinite(out->start_phase) || out->start_phase < 0.0f ||
        out->start_phase >= 1.0f || !isfinite(out->start_slope) || !out->allocator.alloc != !out->allocator.free)
        return SW_ERROR_INVALID_ARGUMENT;
    return out->bind ? sw__walk_read_desc(model, out->bind, bind) : SW_OK;
}

/* A character's block (sw__layout): the struct, then the limits (lo and hi, C each) when asked,
 * then its own walk when it binds one. With memory NULL it only measures; else the character
 * stands at memory and its limits are pointed into the block, and *out_walk gets where its own
 * walk goes (NULL without one). Returns the block's size. */
static size_t character_layout(const sw_model *model, const sw_character_desc *d, const sw_walk_desc *bind,
                               void *memory, sw_walk **out_walk) {
    const size_t c = (size_t)model->info.channel_count;
    sw__layout l = {memory, 0};
    sw_character *ch = sw__layout_take(&l, sizeof(sw_character));
    float *limits = d->limits ? sw__layout_take(&l, 2 * c * sizeof(float)) : NULL;
    sw_walk *walk = d->bind ? sw__layout_take(&l, sw__walk_size(model, bind->frame_count)) : NULL;
    if (ch && limits) {
        ch->lo = limits;
        ch->hi = limits + c;
    }
    if (out_walk) *out_walk = walk;
    return l.size;
}

sw_result sw_character_memory_size(const sw_model *model, const sw_character_desc *desc, size_t *out_bytes,
                                   size_t *out_scratch_bytes) {
    sw_character_desc d;
    sw_walk_desc bind;
    sw_result r = read_desc(model, desc, &d, &bind);
    if (r != SW_OK) return r;
    size_t scratch = 0;
    if (d.bind) sw__walk_scratch_size(model, bind.frame_count, &scratch); /* checked by read_desc */
    if (out_bytes) *out_bytes = character_layout(model, &d, &bind, NULL, NULL);
    if (out_scratch_bytes) *out_scratch_bytes = scratch;
    return SW_OK;
}

sw_result sw_character_create(const sw_model *model, const sw_character_desc *desc, sw_character **out) {
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    *out = NULL;
    sw_character_desc d;
    sw_walk_desc bind;
    sw_result r = read_desc(model, desc, &d, &bind);
    if (r == SW_OK && d.bind) r = sw__walk_check_values(model, &bind);
    if (r != SW_OK) return r;
    const int C = model->info.channel_count;
    sw_allocator a = sw__allocator_or_default(d.allocator);
    size_t size = character_layout(model, &d, &bind, NULL, NULL);
    void *block = a.alloc(size, a.user);
    if (!block) return SW_ERROR_OUT_OF_MEMORY;
    memset(block, 0, size);
    sw_character *ch = block;
    sw_walk *walk;
    character_layout(model, &d, &bind, block, &walk);
    if (walk) {
        walk->allocator = a;
        r = sw__walk_bind(model, &bind, a, walk);
        if (r != SW_OK) {
            a.free(block, a.user);
            return r;
        }
        ch->walk = walk;
    } else {
        ch->walk = d.walk;
    }
    ch->allocator = a;
    ch->model = model;
    ch->smoothing_time = d.smoothing_time;
    ch->limits = d.limits != 0;
    double factor = d.extrapolation > 0.0f ? (double)d.extrapolation : 1.5;
    const sw_model_info *info = &model->info;
    ch->slope_max = model->has_side[0] && info->parameter_max > 0 ? (float)(factor * info->parameter_max) : 0.0f;
    ch->slope_min = model->has_side[1] && info->parameter_min < 0 ? (float)(factor * info->parameter_min) : 0.0f;
    if (d.limits) {
        float margin = d.limit_margin == SW_LIMIT_MARGIN_NONE ? 0.0f : d.limit_margin > 0.0f ? d.limit_margin : 10.0f;
        for (int c = 0; c < C; c++) {
            float lo = fminf(model->ranges[2 * c], ch->walk->own_range[2 * c]);
            float hi = fmaxf(model->ranges[2 * c + 1], ch->walk->own_range[2 * c + 1]);
            ch->lo[c] = lo - margin;
            ch->hi[c] = hi + margin;
        }
    }
    ch->phase = ch->phase_before = d.start_phase;
    float start = d.start_slope;
    ch->clamped = start > ch->slope_max || start < ch->slope_min;
    ch->requested = start;
    ch->slope = fminf(fmaxf(start, ch->slope_min), ch->slope_max);
    *out = ch;
    return SW_OK;
}

void sw_character_destroy(sw_character *ch) {
    if (ch) ch->allocator.free(ch, ch->allocator.user);
}

/* The slope part of an update: the requested slope, clamped, through the filter. Returns 1
 * when dt is a valid step of time (the phase may then advance by it), 0 otherwise. */
static int step_slope(sw_character *ch, float dt, float slope) {
    if (isfinite(slope)) ch->requested = slope;
    float target = ch->requested;
    ch->clamped = target > ch->slope_max || target < ch->slope_min;
    target = fminf(fmaxf(target, ch->slope_min), ch->slope_max);
    if (ch->smoothing_time <= 0.0f) ch->slope = target; /* unsmoothed: applies even when paused */
    if (!(dt > 0.0f) || !isfinite(dt)) return 0;
    if (ch->smoothing_time > 0.0f) {
        /* Critically damped spring toward the target, stepped in closed form for a constant
         * target over dt with exp(-w dt) replaced by the rational 1 / (1 + x + 0.48 x^2 +
         * 0.235 x^3), x = w dt (Game Programming Gems 4, 1.10; within 0.13 % of exp for
         * x <= 1): the decay stays in (0, 1], so it is stable for any dt and does not
         * overshoot a step (test_slope_ramp_no_pop). */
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
    return 1;
}

/* Moves the phase by `cycles`, modulo 1, keeping it in [0, 1). */
static void advance(sw_character *ch, double cycles) {
    ch->phase_before = ch->phase;
    ch->phase += cycles;
    ch->phase -= floor(ch->phase);
    if (!(ch->phase >= 0.0 && ch->phase < 1.0)) ch->phase = 0.0;
}

/* The whole update: the slope, then the phase by dt / T(slope). */
static void update(sw_character *ch, float dt, float slope) {
    ch->last_step = 0.0;
    ch->phase_before = ch->phase;
    if (step_slope(ch, dt, slope)) {
        ch->last_step = (double)dt / (ch->walk->duration * duration_ratio(ch->model, ch->slope));
        advance(ch, ch->last_step);
    }
}

/* Puts the phase at `phase` (modulo 1); the step it went is the difference taken the short
 * way round, in [-1/2, 1/2). */
static void set_phase(sw_character *ch, double phase) {
    double before = ch->phase;
    ch->phase = 0.0;
    advance(ch, phase);
    double step = ch->phase - before;
    ch->last_step = step - floor(step + 0.5);
    ch->phase_before = before;
}

sw_result sw_character_update(sw_character *ch, float dt, float slope) {
    if (!ch) return SW_ERROR_INVALID_ARGUMENT;
    update(ch, dt, slope);
    return SW_OK;
}

sw_result sw_character_update_slope(sw_character *ch, float dt, float slope) {
    if (!ch) return SW_ERROR_INVALID_ARGUMENT;
    step_slope(ch, dt, slope);
    return SW_OK;
}

sw_result sw_character_set_phase(sw_character *ch, float phase) {
    if (!ch || !isfinite(phase)) return SW_ERROR_INVALID_ARGUMENT;
    set_phase(ch, (double)phase);
    return SW_OK;
}

sw_result sw_character_advance_phase(sw_character *ch, float delta) {
    if (!ch || !isfinite(delta)) return SW_ERROR_INVALID_ARGUMENT;
    ch->last_step = (double)delta;
    advance(ch, (double)delta);
    return SW_OK;
}

sw_result sw_character_sync(sw_character *follower, const sw_character *leader) {
    if (!follower || !leader) return SW_ERROR_INVALID_ARGUMENT;
    set_phase(follower, leader->phase);
    return SW_OK;
}

/* The reference time (0..M-1) that own frame time t (0..N-1) stands for: w(t) = tau^-1(t),
 * the monotone cubic Hermite through the walk's w(n) at frame i = floor(t). */
static inline float reference_time(const sw_walk *w, float t, int i) {
    float f = t - (float)i, f2 = f * f, f3 = f2 * f;
    float h00 = 2.0f * f3 - 3.0f * f2 + 1.0f, h10 = f3 - 2.0f * f2 + f, h01 = 3.0f * f2 - 2.0f * f3, h11 = f3 - f2;
    float r = h00 * w->ref_time[i] + h10 * w->ref_rate[i] + h01 * w->ref_time[i + 1] + h11 * w->ref_rate[i + 1];
    float last = (float)(w->ref_frames - 1);
    return r < 0.0f ? 0.0f : r > last ? last : r;
}

/* Where the pose at the current phase is sampled: four own frames around t = p (N - 1) and
 * four reference frames of the difference vector around w(t), with their Catmull-Rom
 * weights (the difference vector's already multiplied by the slope), so the pose is C1 in
 * the phase, across frames and across the loop's seam. */
typedef struct sample_at {
    const float *a;  /* own frame i - 1 (padded rows); frames i .. i + 2 follow at C apart */
    const float *d;  /* D at reference frame m - 1 (padded rows); NULL when the slope adds nothing */
    float wa[4], wd[4];
    float lift;      /* added to the root's height: -ground(slope), so the pose's ground passes
                        through the character's origin (sw_model_gait) */
} sample_at;

static inline void locate(const sw_character *ch, sample_at *s) {
    const sw_walk *w = ch->walk;
    const int C = w->channels, N = w->frames;
    double t = ch->phase * (double)(N - 1);
    int i = (int)t;
    if (i > N - 2) i = N - 2;
    sw__catmull_rom((float)(t - (double)i), s->wa);
    s->a = w->own_padded + (size_t)i * (size_t)C;
    const float slope = ch->slope;
    const int side = slope > 0.0f ? 0 : slope < 0.0f ? 1 : -1;
    s->d = NULL;
    s->wd[0] = s->wd[1] = s->wd[2] = s->wd[3] = 0.0f;
    s->lift = 0.0f;
    if (side >= 0 && ch->model->gait[side].known) {
        /* the curve is the data's within its range and extrapolates as far as the default
         * extrapolation reaches (1.5 x), no farther: beyond, it holds its last value */
        const sw_model_gait *g = &ch->model->gait[side].lines;
        const sw_model_info *info = &ch->model->info;
        double v = (double)slope, far = 1.5 * (side ? info->parameter_min : info->parameter_max);
        if (side ? v < far : v > far) v = far;
        s->lift = (float)(-(g->ground_linear * v + g->ground_square * v * v) * (double)w->ground_scale);
    }
    if (side >= 0 && ch->model->direction[side]) {
        float r = reference_time(w, (float)t, i);
        int m = (int)r;
        if (m > w->ref_frames - 2) m = w->ref_frames - 2;
        sw__catmull_rom(r - (float)m, s->wd);
        for (int k = 0; k < 4; k++) s->wd[k] *= slope;
        s->d = ch->model->direction_padded[side] + (size_t)m * (size_t)C;
    }
}

/* The level pose (the own cycle alone) of channels [c0, c0 + n) into out[0 .. n). */
static inline void sample_level(const sw_character *ch, const sample_at *s, int c0, int n, float *out) {
    const size_t C = (size_t)ch->walk->channels;
    const float *a0 = s->a + c0, *a1 = a0 + C, *a2 = a1 + C, *a3 = a2 + C;
    const float w0 = s->wa[0], w1 = s->wa[1], w2 = s->wa[2], w3 = s->wa[3];
    for (int k = 0; k < n; k++) out[k] = w0 * a0[k] + w1 * a1[k] + w2 * a2[k] + w3 * a3[k];
}

/* The pose of channels [c0, c0 + n) into out[0 .. n): own(t) + slope D(w(t)), limited. */
static inline void sample_channels(const sw_character *ch, const sample_at *s, int c0, int n, float *out) {
    if (!s->d) {
        sample_level(ch, s, c0, n, out);
    } else {
        const size_t C = (size_t)ch->walk->channels;
        const float *a0 = s->a + c0, *a1 = a0 + C, *a2 = a1 + C, *a3 = a2 + C;
        const float *d0 = s->d + c0, *d1 = d0 + C, *d2 = d1 + C, *d3 = d2 + C;
        const float w0 = s->wa[0], w1 = s->wa[1], w2 = s->wa[2], w3 = s->wa[3];
        const float g0 = s->wd[0], g1 = s->wd[1], g2 = s->wd[2], g3 = s->wd[3];
        for (int k = 0; k < n; k++)
            out[k] = (w0 * a0[k] + w1 * a1[k] + w2 * a2[k] + w3 * a3[k]) + (g0 * d0[k] + g1 * d1[k] + g2 * d2[k] + g3 * d3[k]);
    }
    const int height = ch->model->root_height - c0;
    if (height >= 0 && height < n) out[height] += s->lift;
    if (ch->limits) {
        const float *lo = ch->lo + c0, *hi = ch->hi + c0;
        for (int k = 0; k < n; k++) out[k] = fminf(fmaxf(out[k], lo[k]), hi[k]);
    }
}

static void pose_channels(const sw_character *ch, float *out) {
    sample_at s;
    locate(ch, &s);
    sample_channels(ch, &s, 0, ch->walk->channels, out);
}

sw_result sw_character_pose(const sw_character *ch, float *out_channels, size_t capacity) {
    if (!ch || !out_channels) return SW_ERROR_INVALID_ARGUMENT;
    if (capacity < (size_t)ch->walk->channels) return SW_ERROR_BUFFER_TOO_SMALL;
    pose_channels(ch, out_channels);
    return SW_OK;
}

/* sin and cos of n half-angles given in degrees, to about 1e-7: Cody-Waite reduction to
 * [-pi/4, pi/4] and the Cephes minimax polynomials, branch-free so the loop vectorises. libm's
 * sinf and cosf, two calls per rotation channel, were most of a quaternion pose. Beyond
 * |x| = 8192 rad the reduction loses digits; such angles are reduced modulo 720 degrees and
 * go through libm. */
static void half_angle_sincos(const float *deg, int n, float *out_s, float *out_c) {
    for (int i = 0; i < n; i++) {
        float x = deg[i] * 0.0087266462599716f; /* degrees to radians, halved */
        float q = x * 0.63661977236758134f;     /* x / (pi / 2), rounded by a cast */
        q = fabsf(x) <= 8192.0f ? q : 0.0f;     /* a larger q overflows the cast; libm takes those below */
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
            /* reduced in degrees first (fmodf is exact): the product of a huge angle and pi/360
             * would keep no digit of the angle's turn */
            float x = fmodf(deg[i], 720.0f) * 0.0087266462599716f;
            out_s[i] = sinf(x);
            out_c[i] = cosf(x);
        }
}

/* Channels and joints go through the quaternion output in blocks: whole joints, at most
 * BLOCK channels and BLOCK joints, their values and half-angle sines on the stack. */
enum { BLOCK = 96 };

/* The block that starts at joint j: joints [j, *out_end), channels [returned, + *out_count). */
static int next_block(const sw_model *model, int j, int *out_end, int *out_count) {
    const sw_model_joint *joints = model->joints;
    const int J = model->info.joint_count, c0 = joints[j].first_channel;
    if (j == 0 && J <= BLOCK && model->info.channel_count <= BLOCK) { /* most skeletons: one block */
        *out_end = J;
        *out_count = model->info.channel_count;
        return 0;
    }
    int e = j;
    while (e < J && e - j < BLOCK && joints[e].first_channel + joints[e].channel_count - c0 <= BLOCK) e++;
    *out_end = e;
    *out_count = joints[e - 1].first_channel + joints[e - 1].channel_count - c0;
    return c0;
}

/* Local rotations of joints [j0, j1) from their channel values (vals[0] is channel c0, n
 * values): each joint's product R = R1 R2 R3 in listed order (as the forward kinematics
 * composes it), 4 floats (x, y, z, w) per joint into q. */
static void joint_rotations(const sw_model *model, int j0, int j1, int c0, const float *vals, int n, float *q) {
    float sn[BLOCK], cs[BLOCK];
    half_angle_sincos(vals, n, sn, cs);
    for (int j = j0; j < j1; j++) {
        const sw_model_joint *joint = &model->joints[j];
        float x = 0.0f, y = 0.0f, z = 0.0f, w = 1.0f;
        for (int k = 0; k < joint->channel_count; k++) {
            int c = joint->first_channel + k - c0, type = joint->channels[k];
            if (type < 3) continue;
            float s = sn[c], o = cs[c], nx, ny, nz, nw;
            /* (x, y, z, w) * (s e_axis, o), Hamilton product */
            if (type == 3) {
                nx = w * s + x * o, ny = y * o + z * s, nz = z * o - y * s, nw = w * o - x * s;
            } else if (type == 4) {
                nx = x * o - z * s, ny = w * s + y * o, nz = x * s + z * o, nw = w * o - y * s;
            } else {
                nx = x * o + y * s, ny = y * o - x * s, nz = w * s + z * o, nw = w * o - z * s;
            }
            x = nx, y = ny, z = nz, w = nw;
        }
        float *out = q + 4 * (size_t)(j - j0);
        out[0] = x;
        out[1] = y;
        out[2] = z;
        out[3] = w;
    }
}

/* The root's position channels from the first block's values (0 where it has none). */
static void root_position(const sw_model *model, const float *vals, float out[3]) {
    const sw_model_joint *root = &model->joints[0];
    out[0] = out[1] = out[2] = 0.0f;
    for (int k = 0; k < root->channel_count; k++)
        if (root->channels[k] < 3) out[root->channels[k]] = vals[root->first_channel + k];
}

sw_result sw_character_pose_quat(const sw_character *ch, float *out_rotations, size_t capacity,
                                 float out_root_position[3]) {
    if (!ch || !out_rotations || !out_root_position) return SW_ERROR_INVALID_ARGUMENT;
    const sw_model *model = ch->model;
    const int J = model->info.joint_count;
    if (capacity / 4 < (size_t)J) return SW_ERROR_BUFFER_TOO_SMALL;
    sample_at s;
    locate(ch, &s);
    float vals[BLOCK], root[3];
    for (int j = 0, end, n; j < J; j = end) {
        int c0 = next_block(model, j, &end, &n);
        sample_channels(ch, &s, c0, n, vals);
        if (j == 0) root_position(model, vals, root);
        joint_rotations(model, j, end, c0, vals, n, out_rotations + 4 * (size_t)j);
    }
    for (int k = 0; k < 3; k++) out_root_position[k] = root[k];
    return SW_OK;
}

/* The delta between a joint's full rotation q and its level rotation b, in place in q:
 * q * conj(b) (pre-multiplied) or conj(b) * q (post-multiplied), on the hemisphere w >= 0 so
 * that an engine weighting it (a slerp from the identity) turns the short way. */
static void delta_rotation(float q[4], const float b[4], int post) {
    const float bx = -b[0], by = -b[1], bz = -b[2], bw = b[3]; /* conj(b) */
    float x, y, z, w;
    if (!post) { /* q * conj(b) */
        x = q[3] * bx + q[0] * bw + q[1] * bz - q[2] * by;
        y = q[3] * by - q[0] * bz + q[1] * bw + q[2] * bx;
        z = q[3] * bz + q[0] * by - q[1] * bx + q[2] * bw;
        w = q[3] * bw - q[0] * bx - q[1] * by - q[2] * bz;
    } else { /* conj(b) * q */
        x = bw * q[0] + bx * q[3] + by * q[2] - bz * q[1];
        y = bw * q[1] - bx * q[2] + by * q[3] + bz * q[0];
        z = bw * q[2] + bx * q[1] - by * q[0] + bz * q[3];
        w = bw * q[3] - bx * q[0] - by * q[1] - bz * q[2];
    }
    float sign = w < 0.0f ? -1.0f : 1.0f;
    q[0] = sign * x;
    q[1] = sign * y;
    q[2] = sign * z;
    q[3] = sign * w;
}

sw_result sw_character_pose_additive(const sw_character *ch, sw_additive_mode mode, float *out_delta_rotations,
                                     size_t capacity, float out_root_delta[3]) {
    if (!ch || !out_delta_rotations || !out_root_delta ||
        (mode != SW_ADDITIVE_PRE_MULTIPLY && mode != SW_ADDITIVE_POST_MULTIPLY))
        return SW_ERROR_INVALID_ARGUMENT;
    const sw_model *model = ch->model;
    const int J = model->info.joint_count;
    if (capacity / 4 < (size_t)J) return SW_ERROR_BUFFER_TOO_SMALL;
    sample_at s;
    locate(ch, &s);
    if (!s.d) { /* the slope adds nothing: the full pose is the level pose */
        for (int j = 0; j < J; j++) {
            float *q = out_delta_rotations + 4 * (size_t)j;
            q[0] = q[1] = q[2] = 0.0f;
            q[3] = 1.0f;
        }
        out_root_delta[0] = out_root_delta[1] = out_root_delta[2] = 0.0f;
        return SW_OK;
    }
    float full[BLOCK], level[BLOCK], base[4 * BLOCK], root_full[3], root_level[3];
    for (int j = 0, end, n; j < J; j = end) {
        int c0 = next_block(model, j, &end, &n);
        sample_channels(ch, &s, c0, n, full);
        sample_level(ch, &s, c0, n, level);
        if (j == 0) {
            root_position(model, full, root_full);
            root_position(model, level, root_level);
        }
        float *q = out_delta_rotations + 4 * (size_t)j;
        joint_rotations(model, j, end, c0, full, n, q);
        joint_rotations(model, j, end, c0, level, n, base);
        for (int k = 0; k < end - j; k++) delta_rotation(q + 4 * k, base + 4 * k, mode == SW_ADDITIVE_POST_MULTIPLY);
    }
    for (int k = 0; k < 3; k++) out_root_delta[k] = root_full[k] - root_level[k];
    return SW_OK;
}

sw_result sw_character_get_state(const sw_character *ch, sw_character_state *out) {
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    if (!ch) {
        memset(out, 0, sizeof *out);
        return SW_ERROR_INVALID_ARGUMENT;
    }
    double ratio = duration_ratio(ch->model, ch->slope);
    /* Within 3e-8 of 1 the double phase rounds up to 1.0f: keep the float in [0, 1). */
    float phase = (float)ch->phase;
    out->phase = phase < 1.0f ? phase : nextafterf(1.0f, 0.0f);
    out->slope = ch->slope;
    out->cycle_duration = (float)(ch->walk->duration * ratio);
    out->time_scale = (float)(1.0 / ratio);
    out->root_speed = (float)((double)ch->walk->ground_speed * stride_ratio(ch->model, ch->slope) / ratio);
    out->clamped = ch->clamped;
    return SW_OK;
}

sw_result sw_character_root_motion(const sw_character *ch, float out_displacement[3]) {
    if (!ch || !out_displacement) return SW_ERROR_INVALID_ARGUMENT;
    const sw_walk *w = ch->walk;
    double stride = (double)w->ground_speed * w->duration * stride_ratio(ch->model, ch->slope);
    double along = stride * ch->last_step, angle = (double)ch->slope * (3.14159265358979323846 / 180.0);
    out_displacement[0] = 0.0f;
    out_displacement[1] = (float)(along * sin(angle));
    out_displacement[2] = (float)(along * cos(angle));
    return SW_OK;
}

/* Checks a job read under the growth rule. */
static sw_result check_job(const sw_pose_job *job) {
    if ((job->count > 0 && !job->characters) || !isfinite(job->dt)) return SW_ERROR_INVALID_ARGUMENT;
    if (job->count == 0) return SW_OK;
    const sw_model *model = job->characters[0] ? job->characters[0]->model : NULL;
    if (!model) return SW_ERROR_INVALID_ARGUMENT;
    for (size_t i = 0; i < job->count; i++)
        if (!job->characters[i] || job->characters[i]->model != model) return SW_ERROR_INVALID_ARGUMENT;
    if (job->phases)
        for (size_t i = 0; i < job->count; i++)
            if (!isfinite(job->phases[i])) return SW_ERROR_INVALID_ARGUMENT;
    if (job->out_channels) {
        const size_t C = (size_t)model->info.channel_count, rows = job->count - 1;
        if (job->stride < C) return SW_ERROR_INVALID_ARGUMENT;
        /* The last row starts at rows x stride and holds C floats. Below half the bits of
         * size_t each, rows x stride + C cannot wrap (C is capped far below); only larger
         * values pay for the division that proves it. */
        const size_t half = (size_t)1 << (sizeof(size_t) * 4);
        if ((rows >= half || job->stride >= half) && rows > (SIZE_MAX - C) / job->stride)
            return SW_ERROR_BUFFER_TOO_SMALL;
        if (job->out_capacity < rows * job->stride + C) return SW_ERROR_BUFFER_TOO_SMALL;
    }
    return SW_OK;
}

/* The job under the growth rule (in place when it has this library's layout) and checked:
 * *out points to it, or the call fails. */
static sw_result read_job(const sw_pose_job *job, sw_pose_job *local, const sw_pose_job **out) {
    if (!job) return SW_ERROR_INVALID_ARGUMENT;
    *out = sw__desc_view(job, local, sizeof *job, sizeof *job);
    return *out ? check_job(*out) : SW_ERROR_INVALID_ARGUMENT;
}

sw_result sw_pose_job_validate(const sw_pose_job *job) {
    sw_pose_job local;
    const sw_pose_job *j;
    return read_job(job, &local, &j);
}

sw_result sw_pose_job_run(const sw_pose_job *job) {
    sw_pose_job local;
    const sw_pose_job *j;
    sw_result r = read_job(job, &local, &j);
    if (r != SW_OK) return r;
    /* in locals: the characters' stores could otherwise alias the job and force reloads */
    sw_character *const *characters = j->characters;
    const float *slopes = j->slopes, *phases = j->phases, dt = j->dt;
    float *out = j->out_channels;
    const size_t count = j->count, stride = j->stride;
    for (size_t i = 0; i < count; i++) {
        sw_character *ch = characters[i];
        float slope = slopes ? slopes[i] : ch->requested;
        if (phases) {
            step_slope(ch, dt, slope);
            set_phase(ch, (double)phases[i]);
        } else {
            update(ch, dt, slope);
        }
        if (out) pose_channels(ch, out + i * stride);
    }
    return SW_OK;
}
