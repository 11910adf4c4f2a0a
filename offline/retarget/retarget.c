/* The model retarget (docs/retarget.md, "What moves"): a loaded model's reference cycle, mean,
 * components, weights and ranges moved onto a character's skeleton through the pose transfer,
 * written as the same model format. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/retarget.h"
#include "angle.h"
#include "io/error_internal.h"
#include "motion/root_layout.h"
#include "retarget/retarget_internal.h"

sw_result sw_model_skeleton(const sw_model *model, sw_skeleton *out) {
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    sw_model_info info;
    if (!model || sw_model_get_info(model, &info) != SW_OK) return SW_ERROR_INVALID_ARGUMENT;
    out->joints = calloc((size_t)info.joint_count, sizeof *out->joints);
    if (!out->joints) return SW_ERROR_OUT_OF_MEMORY;
    for (int j = 0; j < info.joint_count; j++) {
        sw_model_joint mj;
        sw_model_get_joint(model, j, &mj);
        sw_joint *joint = &out->joints[j];
        snprintf(joint->name, sizeof joint->name, "%s", mj.name);
        joint->parent = mj.parent;
        memcpy(joint->offset, mj.offset, sizeof joint->offset);
        joint->channel_count = mj.channel_count;
        for (int c = 0; c < mj.channel_count; c++) joint->channels[c] = (sw_channel_type)mj.channels[c];
        joint->first_channel = mj.first_channel;
        joint->has_end_site = mj.has_end_site;
        memcpy(joint->end_site, mj.end_site, sizeof joint->end_site);
    }
    out->joint_count = info.joint_count;
    out->channel_count = info.channel_count;
    return SW_OK;
}

void sw_retarget_free(sw_retarget *rt) {
    if (!rt) return;
    sw_skeleton_free(&rt->skeleton);
    free(rt->reference);
    free(rt->mean);
    free(rt->weights);
    free(rt->ranges);
    for (int s = 0; s < 2; s++) {
        free(rt->components[s]);
        free(rt->pca_index[s]);
        free(rt->r[s]);
        free(rt->intercept[s]);
        free(rt->slope[s]);
    }
    memset(rt, 0, sizeof *rt);
}

static int is_rotation(sw_channel_type c) { return c >= SW_CHANNEL_XROTATION && c <= SW_CHANNEL_ZROTATION; }

/* What a retarget works with: both skeletons' anatomies, the transfer, the model's sizes and a
 * pose buffer in each layout. */
typedef struct job {
    const sw_model *model;
    sw_model_info info;
    sw_skeleton from_skeleton;
    sw__anatomy from, to;
    sw__transfer transfer;
    int M, C, C2;
    double *pose, *moved; /* C and C2 values */
    double *rotation;     /* C2: 1 on the target's rotation channels */
} job;

static void job_free(job *b) {
    sw__transfer_free(&b->transfer);
    sw__anatomy_free(&b->to);
    sw__anatomy_free(&b->from);
    sw_skeleton_free(&b->from_skeleton);
    free(b->pose);
    free(b->moved);
    free(b->rotation);
}

/* The side's largest fitted value: the change is transferred as it stands there. */
static double side_extreme(const job *b, int side) {
    double v = side == 0 ? b->info.parameter_max : b->info.parameter_min;
    if (side == 0 && v <= 0) v = b->info.parameter_min; /* a single side fitted below level */
    return v != 0 ? v : (side == 0 ? 1.0 : -1.0);
}

/* out = the target pose of the source pose `values` (floats of the model) plus `add` (scaled),
 * Euler angles nearest to near. */
static void move(job *b, const float *values, const float *add, double scale, const double *near, double *out) {
    for (int c = 0; c < b->C; c++) b->pose[c] = (double)values[c] + (add ? scale * (double)add[c] : 0.0);
    sw__transfer_pose(&b->transfer, b->pose, near, out);
}

/* The reference cycle and the mean, frame by frame, each frame's angles nearest the previous. */
static void move_cycles(job *b, sw_retarget *rt) {
    const float *ref = sw_model_reference(b->model), *mean = sw_model_mean(b->model);
    for (int m = 0; m < b->M; m++) {
        double *r = rt->reference + (size_t)m * (size_t)b->C2;
        move(b, ref + (size_t)m * (size_t)b->C, NULL, 0, m ? r - b->C2 : NULL, r);
        move(b, mean + (size_t)m * (size_t)b->C, NULL, 0, r, rt->mean + (size_t)m * (size_t)b->C2);
    }
}

/* One side: each component as the change its share of the line makes at the side's extreme
 * value, per unit of the parameter; unit length again, the slope taking the length. */
static sw_result move_side(job *b, sw_retarget *rt, int s, sw_error *err) {
    sw_model_side side;
    sw_model_get_side(b->model, s, &side);
    const int K = side.component_count;
    const size_t mc = (size_t)b->M * (size_t)b->C, mc2 = (size_t)b->M * (size_t)b->C2;
    const float *ref = sw_model_reference(b->model);
    double theta = side_extreme(b, side.side);
    rt->components[s] = malloc((size_t)K * mc2 * sizeof *rt->components[s]);
    rt->pca_index[s] = malloc((size_t)K * sizeof *rt->pca_index[s]);
    rt->r[s] = malloc((size_t)K * sizeof *rt->r[s]);
    rt->intercept[s] = malloc((size_t)K * sizeof *rt->intercept[s]);
    rt->slope[s] = malloc((size_t)K * sizeof *rt->slope[s]);
    if (!rt->components[s] || !rt->pca_index[s] || !rt->r[s] || !rt->intercept[s] || !rt->slope[s]) {
        sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, "retarget", 0, 0, "out of memory");
        return SW_ERROR_OUT_OF_MEMORY;
    }
    for (int k = 0; k < K; k++) {
        double *e = rt->components[s] + (size_t)k * mc2, length = 0;
        const float *src = side.components + (size_t)k * mc;
        double step = theta * side.slope[k];
        for (int m = 0; m < b->M; m++) {
            double *row = e + (size_t)m * (size_t)b->C2;
            const double *at = rt->reference + (size_t)m * (size_t)b->C2;
            move(b, ref + (size_t)m * (size_t)b->C, src + (size_t)m * (size_t)b->C, step, at, b->moved);
            for (int c = 0; c < b->C2; c++) {
                double d = b->moved[c] - at[c];
                row[c] = (b->rotation[c] ? sw__angle_wrap(d) : d) / theta;
                length += row[c] * row[c];
            }
        }
        length = sqrt(length);
        double sign = side.slope[k] < 0 ? -1.0 : 1.0;
        if (length > 0) {
            for (size_t i = 0; i < mc2; i++) e[i] *= sign / length;
        } else { /* the component moves no joint the character has: no change, any unit vector */
            e[0] = 1.0;
        }
        rt->pca_index[s][k] = side.pca_index[k];
        rt->r[s][k] = side.r[k];
        rt->slope[s][k] = sign * length;
        /* the level walk's score keeps its place on the line: intercept / slope is unchanged */
        rt->intercept[s][k] = side.slope[k] != 0 ? side.intercept[k] * rt->slope[s][k] / side.slope[k] : side.intercept[k];
    }
    rt->data.sides[s] = (sw_model_side_data){side.side, K, rt->pca_index[s], rt->r[s], rt->intercept[s], rt->slope[s],
                                             rt->components[s], side.cycle_intercept, side.cycle_slope};
    return SW_OK;
}

/* The source joints whose figures a target slot takes: the same role's, or for a spine joint
 * the source's spine joints (its chest when it has none). */
static int source_joints(const job *b, int slot, int *out) {
    int n = 0;
    if (slot < SW_ROLE_COUNT) {
        if (b->from.slot_joint[slot] >= 0) out[n++] = b->from.slot_joint[slot];
        return n;
    }
    for (int i = 0; i < b->from.roles.spine_count; i++) out[n++] = b->from.roles.spine[i];
    if (n == 0 && b->from.slot_joint[SW_ROLE_CHEST] >= 0) out[n++] = b->from.slot_joint[SW_ROLE_CHEST];
    return n;
}

/* The DTW weights: each target role joint's rotation channels take the largest weight of its
 * source joints' rotation channels; the root's position channels the source root's. */
static sw_result move_weights(job *b, sw_retarget *rt, sw_error *err) {
    const float *w = sw_model_weights(b->model);
    const sw_skeleton *fs = &b->from_skeleton, *ts = b->to.skeleton;
    double total = 0;
    for (int j = 0; j < ts->joint_count; j++) {
        const sw_joint *joint = &ts->joints[j];
        int slot = b->to.slot_of[j], src[SW_ROLES_MAX_SPINE + 1], n = slot >= 0 ? source_joints(b, slot, src) : 0;
        double most = 0;
        for (int i = 0; i < n; i++)
            for (int c = 0; c < fs->joints[src[i]].channel_count; c++)
                if (is_rotation(fs->joints[src[i]].channels[c])) most = fmax(most, (double)w[fs->joints[src[i]].first_channel + c]);
        for (int c = 0; c < joint->channel_count; c++) {
            double v = 0;
            if (is_rotation(joint->channels[c])) v = most;
            else if (j == 0 && fs->joints[0].channel_count > 0)
                for (int q = 0; q < fs->joints[0].channel_count; q++)
                    if (fs->joints[0].channels[q] == joint->channels[c]) v = w[fs->joints[0].first_channel + q];
            rt->weights[joint->first_channel + c] = v;
            total += v;
        }
    }
    if (!(total > 0)) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, b->to.name, 0, 0,
                      "none of the character's joints takes a weighted channel of the model (the model weighs joints "
                      "whose roles the character lacks), so its cycle cannot be aligned");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    return SW_OK;
}

/* How far a channel's fitted range reaches beyond the source reference and its change at the
 * sides' extremes: the spread of the people around the reference. The change is the sum of the
 * components times their slopes, as move_ranges sums the moved ones (not the loader's
 * difference vector, which is closed at its seam), so that on the model's own skeleton the
 * moved ranges hold the model's. */
static double source_spread(const job *b, int channel) {
    const float *ref = sw_model_reference(b->model), *ranges = sw_model_channel_ranges(b->model);
    const size_t mc = (size_t)b->M * (size_t)b->C;
    double lo = INFINITY, hi = -INFINITY;
    for (int s = -1; s < b->info.side_count; s++) {
        sw_model_side side = {0};
        double theta = 0;
        if (s >= 0) {
            sw_model_get_side(b->model, s, &side);
            theta = side_extreme(b, side.side);
        }
        for (int m = 0; m < b->M; m++) {
            size_t i = (size_t)m * (size_t)b->C + (size_t)channel;
            double d = 0.0;
            for (int k = 0; k < side.component_count; k++) d += side.slope[k] * (double)side.components[(size_t)k * mc + i];
            double v = (double)ref[i] + theta * d;
            lo = fmin(lo, v);
            hi = fmax(hi, v);
        }
    }
    return fmax(0.0, fmax(lo - (double)ranges[2 * channel], (double)ranges[2 * channel + 1] - hi));
}

/* The ranges for the limits: the hull of the moved reference and of its change at each side's
 * extreme, widened by the largest spread of the source joints the channel's joint takes. */
static void move_ranges(job *b, sw_retarget *rt) {
    const sw_skeleton *fs = &b->from_skeleton, *ts = b->to.skeleton;
    sw__root_layout from_root;
    int has_root = sw__root_layout_of(&fs->joints[0], &from_root);
    const size_t mc2 = (size_t)b->M * (size_t)b->C2;
    for (int c = 0; c < b->C2; c++) rt->ranges[2 * c] = INFINITY, rt->ranges[2 * c + 1] = -INFINITY;
    for (int s = -1; s < b->info.side_count; s++) { /* s = -1: the reference itself */
        const sw_model_side_data *side = s >= 0 ? &rt->data.sides[s] : NULL;
        double theta = side ? side_extreme(b, side->side) : 0;
        for (size_t i = 0; i < mc2; i++) {
            double v = rt->reference[i];
            for (int k = 0; side && k < side->component_count; k++)
                v += theta * side->slope[k] * side->components[(size_t)k * mc2 + i];
            size_t c = i % (size_t)b->C2;
            rt->ranges[2 * c] = fmin(rt->ranges[2 * c], v);
            rt->ranges[2 * c + 1] = fmax(rt->ranges[2 * c + 1], v);
        }
    }
    for (int j = 0; j < ts->joint_count; j++) {
        const sw_joint *joint = &ts->joints[j];
        int slot = b->to.slot_of[j], src[SW_ROLES_MAX_SPINE + 1], n = slot >= 0 ? source_joints(b, slot, src) : 0;
        double spread = 0;
        for (int i = 0; i < n; i++)
            for (int c = 0; c < fs->joints[src[i]].channel_count; c++)
                if (is_rotation(fs->joints[src[i]].channels[c])) spread = fmax(spread, source_spread(b, fs->joints[src[i]].first_channel + c));
        for (int c = 0; c < joint->channel_count; c++) {
            double widen = is_rotation(joint->channels[c]) ? spread : 0;
            if (j == 0 && has_root && !is_rotation(joint->channels[c]))
                widen = source_spread(b, from_root.pos[joint->channels[c]]) * b->transfer.scale;
            rt->ranges[2 * (joint->first_channel + c)] -= widen;
            rt->ranges[2 * (joint->first_channel + c) + 1] += widen;
        }
    }
}

static sw_result prepare(job *b, const sw_model *model, const sw_skeleton *character, const sw_retarget_options *o,
                         sw_error *err) {
    const char *name = o->character_name ? o->character_name : "<character>";
    b->model = model;
    if (sw_model_get_info(model, &b->info) != SW_OK || !sw_skeleton_valid(character)) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, name, 0, 0, "a model and a well-formed character skeleton are required");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    sw__root_layout root;
    if (!sw__root_layout_of(&character->joints[0], &root)) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, name, 0, 0,
                      "the root '%s' needs one position and one rotation channel of each axis", character->joints[0].name);
        return SW_ERROR_INVALID_ARGUMENT;
    }
    sw_result r = sw_model_skeleton(model, &b->from_skeleton);
    if (r != SW_OK) {
        sw__error_set(err, r, name, 0, 0, "out of memory");
        return r;
    }
    r = sw__anatomy_make(&b->from_skeleton, o->model_rest, o->model_map, "the model's skeleton", &b->from, err);
    if (r == SW_OK) r = sw__anatomy_make(character, o->character_rest, o->character_map, name, &b->to, err);
    if (r != SW_OK) return r;
    b->M = b->info.frame_count;
    b->C = b->info.channel_count;
    b->C2 = character->channel_count;
    b->pose = malloc((size_t)b->C * sizeof *b->pose);
    b->moved = malloc((size_t)b->C2 * sizeof *b->moved);
    b->rotation = calloc((size_t)b->C2, sizeof *b->rotation);
    r = b->pose && b->moved && b->rotation ? sw__transfer_make(&b->from, &b->to, &b->transfer) : SW_ERROR_OUT_OF_MEMORY;
    if (r != SW_OK) {
        sw__error_set(err, r, name, 0, 0, "out of memory");
        return r;
    }
    for (int j = 0; j < character->joint_count; j++)
        for (int c = 0; c < character->joints[j].channel_count; c++)
            b->rotation[character->joints[j].first_channel + c] = is_rotation(character->joints[j].channels[c]);
    return SW_OK;
}

/* The model data over the moved arrays, with the model's own numbers. */
static void fill_data(const job *b, sw_retarget *rt) {
    sw_model_data *d = &rt->data;
    d->skeleton = &rt->skeleton;
    d->frame_count = b->M;
    d->people_count = b->info.people_count;
    d->sample_count = b->info.sample_count;
    d->parameter = rt->parameter;
    d->parameter_min = b->info.parameter_min;
    d->parameter_max = b->info.parameter_max;
    d->reference_duration = b->info.reference_duration;
    d->dtw_band = b->info.dtw_band;
    d->dtw_slope_factor = b->info.dtw_slope_factor;
    d->dtw_max_run = b->info.dtw_max_run;
    d->reference = rt->reference;
    d->mean = rt->mean;
    d->weights = rt->weights;
    d->ranges = rt->ranges;
    d->side_count = b->info.side_count;
    /* the fit's alignment (ALGN) on the character's feet: binding repeats it there; the
     * reference's events are phases of the reference's cycle, which the retarget keeps */
    sw_model_alignment al;
    if (sw_model_get_alignment(b->model, &al) == SW_OK && al.right_foot > 0) {
        d->has_alignment = 1;
        d->alignment = al.method;
        d->right_foot = b->to.roles.joint[SW_ROLE_RIGHT_FOOT];
        d->left_foot = b->to.roles.joint[SW_ROLE_LEFT_FOOT];
        if (al.has_gait_events) {
            d->reference_events[SW_GAIT_LEFT_TOE_OFF] = al.reference_events.left_toe_off;
            d->reference_events[SW_GAIT_LEFT_HEEL_STRIKE] = al.reference_events.left_heel_strike;
            d->reference_events[SW_GAIT_RIGHT_TOE_OFF] = al.reference_events.right_toe_off;
        }
        d->events_band = al.events_band;
        d->events_smoothing = al.events_smoothing;
    }
}

sw_result sw_retarget_model(const sw_model *model, const sw_skeleton *character, const sw_retarget_options *options,
                            sw_retarget *out, sw_error *err) {
    sw__error_clear(err);
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    if (!model || !character) return SW_ERROR_INVALID_ARGUMENT;
    sw_retarget_options o = options ? *options : (sw_retarget_options){0};
    job b;
    memset(&b, 0, sizeof b);
    sw_result r = prepare(&b, model, character, &o, err);
    if (r == SW_OK) r = sw_skeleton_copy(character, &out->skeleton);
    if (r == SW_OK) {
        const size_t mc2 = (size_t)b.M * (size_t)b.C2;
        out->reference = malloc(mc2 * sizeof *out->reference);
        out->mean = malloc(mc2 * sizeof *out->mean);
        out->weights = malloc((size_t)b.C2 * sizeof *out->weights);
        out->ranges = malloc(2 * (size_t)b.C2 * sizeof *out->ranges);
        if (!out->reference || !out->mean || !out->weights || !out->ranges) r = SW_ERROR_OUT_OF_MEMORY;
        if (r != SW_OK) sw__error_set(err, r, "retarget", 0, 0, "out of memory");
    }
    if (r == SW_OK) {
        snprintf(out->parameter, sizeof out->parameter, "%s", b.info.parameter);
        fill_data(&b, out);
        move_cycles(&b, out);
        for (int s = 0; r == SW_OK && s < b.info.side_count; s++) r = move_side(&b, out, s, err);
    }
    if (r == SW_OK) r = move_weights(&b, out, err);
    if (r == SW_OK) {
        move_ranges(&b, out);
        out->model_roles = b.from.roles;
        out->character_roles = b.to.roles;
        out->leg_scale = b.transfer.scale;
        for (int slot = 0; slot < SW__SLOT_COUNT; slot++)
            if (b.to.slot_joint[slot] >= 0) {
                int src[SW_ROLES_MAX_SPINE + 1];
                out->transferred_joints += source_joints(&b, slot, src) > 0;
            }
        /* what the loader would refuse, refused here with the writer's reason */
        unsigned char *bytes = NULL;
        size_t size = 0;
        r = sw_model_write_memory(&out->data, &bytes, &size, err);
        free(bytes);
    }
    job_free(&b);
    if (r != SW_OK) sw_retarget_free(out);
    return r;
}
