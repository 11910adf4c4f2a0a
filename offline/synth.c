/* Synthesis: a person's level walk played at a slope through the runtime, so the tool and an
 * engine can never disagree. The root's travel and heading, removed for the statistics, are
 * put back here. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"

/* The first difference between a BVH skeleton and the model's, or 0. */
static int differs_from_model(const sw_model *model, const sw_skeleton *s, char *why, size_t size) {
    sw_model_info info;
    sw_model_get_info(model, &info);
    /* joint by joint first, so the message names the first joint that differs */
    int joints = s->joint_count < info.joint_count ? s->joint_count : info.joint_count;
    for (int j = 0; j < joints; j++) {
        sw_model_joint mj;
        sw_model_get_joint(model, j, &mj);
        const sw_joint *joint = &s->joints[j];
        int same = strcmp(mj.name, joint->name) == 0 && mj.parent == joint->parent &&
                   mj.channel_count == joint->channel_count;
        for (int c = 0; same && c < mj.channel_count; c++) same = mj.channels[c] == (unsigned char)joint->channels[c];
        if (!same) {
            snprintf(why, size, "joint %d ('%s') differs from the model's ('%s') in name, parent or channels", j,
                     joint->name, mj.name);
            return 1;
        }
    }
    if (s->joint_count != info.joint_count || s->channel_count != info.channel_count) {
        snprintf(why, size, "it has %d joints and %d channels, the model %d and %d", s->joint_count, s->channel_count,
                 info.joint_count, info.channel_count);
        return 1;
    }
    return 0;
}



/* Indices of the root's position channels (x, y, z) and rotation channels, and its order. */
typedef struct root_layout {
    int pos[3], rot[3];
    sw_rotation_order order;
} root_layout;

static int root_layout_of(const sw_joint *root, root_layout *out) {
    for (int k = 0; k < 3; k++) out->pos[k] = out->rot[k] = -1;
    for (int c = 0; c < root->channel_count; c++) {
        int t = (int)root->channels[c];
        if (t < 3) out->pos[t] = root->first_channel + c;
        else out->rot[t - 3] = root->first_channel + c;
    }
    for (int k = 0; k < 3; k++)
        if (out->pos[k] < 0 || out->rot[k] < 0) return 0;
    return sw_joint_rotation_order(root, &out->order);
}

sw_result sw_synth(const sw_model *model, const sw_bvh *level, const sw_synth_options *options, sw_bvh *out,
                   sw_synth_result *result, sw_error *err) {
    sw__error_clear(err);
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    sw_synth_options o = options ? *options : (sw_synth_options){0};
    const char *name = o.name ? o.name : "<bvh>";
    if (!model || !level) return SW_ERROR_INVALID_ARGUMENT;
    if (o.cycles == 0) o.cycles = 4;
    if (!isfinite(o.slope) || o.cycles < 1 || o.cycles > 1000 || !(o.extrapolation == 0 || o.extrapolation >= 1)) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, name, 0, 0,
                      "the slope must be finite, cycles 1 to 1000 and the extrapolation factor >= 1");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    char why[256];
    if (differs_from_model(model, &level->skeleton, why, sizeof why)) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, name, 0, 0, "the skeleton is not the model's: %s", why);
        return SW_ERROR_INVALID_ARGUMENT;
    }
    const sw_skeleton *s = &level->skeleton;
    root_layout root;
    if (!root_layout_of(&s->joints[0], &root)) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, name, 0, 0,
                      "the root needs one position and one rotation channel of each axis");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    int foot = o.right_foot ? sw_skeleton_find_joint(s, o.right_foot) : sw_skeleton_find_foot(s, 1);
    if (foot <= 0) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, name, 0, 0, "no right foot joint found; name it with --right-foot");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    /* The model's numbers are on its common character: scale this character's root travel
     * onto it, and back on the way out. */
    double scale = sw_root_scale_to_model(model, s, foot);

    sw_cycle_options co = {o.right_foot, o.left_foot, 0, name, o.right_contacts, o.right_contact_count};
    sw_level_cycle cycle;
    sw_result r = sw_level_cycle_from_bvh(level, &co, scale, &cycle, err);
    if (r != SW_OK) return r;

    sw_character_desc cd = {0};
    cd.cycle = cycle.values;
    cd.frame_count = cycle.frame_count;
    cd.frame_rate = (float)cycle.frame_rate;
    cd.extrapolation = (float)o.extrapolation;
    cd.limits = o.limits;
    cd.start_slope = (float)o.slope;
    sw_character *ch;
    r = sw_character_create(model, &cd, &ch);
    if (r != SW_OK) {
        sw__error_set(err, r, name, 0, 0, "the runtime cannot bind this walk: %s", sw_result_string(r));
        sw_level_cycle_free(&cycle);
        return r;
    }
    sw_character_state state;
    sw_character_get_state(ch, &state);
    double own = (cycle.frame_count - 1) / cycle.frame_rate, period = state.cycle_duration;
    /* Whole cycles without the closing frame, so the clip loops seamlessly: at slope 0 the
     * frames are the input cycle's frames 0..N-2, cycles times over. */
    int frames = (int)floor(o.cycles * period * cycle.frame_rate + 0.5);
    if (frames < 2) frames = 2;
    if (frames > SW_BVH_MAX_FRAMES) frames = SW_BVH_MAX_FRAMES;
    r = sw_bvh_create(s, frames, level->frame_time, out);
    float *pose = malloc((size_t)s->channel_count * sizeof *pose);
    if (r != SW_OK || !pose) {
        free(pose);
        sw_bvh_free(out);
        sw_character_destroy(ch);
        sw_level_cycle_free(&cycle);
        sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, name, 0, 0, "out of memory for %d frames", frames);
        return SW_ERROR_OUT_OF_MEMORY;
    }
    /* Travel: the stride is kept, so over a longer cycle the root moves more slowly. */
    const sw_cycle_travel *tr = &cycle.travel;
    double speed_ratio = own / period, heading = tr->heading_deg;
    const double pi = 3.14159265358979323846;
    double ch_ = cos(heading * pi / 180.0), sh = sin(heading * pi / 180.0);
    double yaw[3] = {0.0, heading, 0.0}, turn[3][3];
    sw_euler_to_rotation(yaw, SW_ORDER_ZXY, turn);
    double previous[3] = {0, 0, 0};
    for (int f = 0; f < frames; f++) {
        if (f > 0) sw_character_update(ch, (float)level->frame_time, (float)o.slope);
        sw_character_pose(ch, pose);
        double *row = out->values + (size_t)f * (size_t)s->channel_count;
        for (int c = 0; c < s->channel_count; c++) row[c] = pose[c];
        double t = f * level->frame_time;
        double px = row[root.pos[0]] + tr->velocity[0] * speed_ratio * t + tr->offset[0];
        double pz = row[root.pos[2]] + tr->velocity[2] * speed_ratio * t + tr->offset[2];
        /* back to the input's heading: the inverse of prepare's turn by -heading */
        row[root.pos[0]] = (ch_ * px + sh * pz) / scale;
        row[root.pos[1]] /= scale;
        row[root.pos[2]] = (-sh * px + ch_ * pz) / scale;
        if (heading != 0.0) {
            double angles[3] = {row[root.rot[0]], row[root.rot[1]], row[root.rot[2]]}, m[3][3], w[3][3];
            sw_euler_to_rotation(angles, root.order, m);
            for (int a = 0; a < 3; a++)
                for (int b = 0; b < 3; b++) w[a][b] = turn[a][0] * m[0][b] + turn[a][1] * m[1][b] + turn[a][2] * m[2][b];
            double near[3] = {f ? previous[0] : angles[0], f ? previous[1] : angles[1] + heading, f ? previous[2] : angles[2]};
            double back[3];
            sw_rotation_to_euler((const double(*)[3])w, root.order, near, back);
            for (int k = 0; k < 3; k++) row[root.rot[k]] = previous[k] = back[k];
        }
    }
    sw_character_get_state(ch, &state);
    if (result) {
        result->slope_used = state.slope;
        result->clamped = state.clamped;
        result->own_duration = own;
        result->cycle_duration = state.cycle_duration;
        result->frames = frames;
    }
    free(pose);
    sw_character_destroy(ch);
    sw_level_cycle_free(&cycle);
    return SW_OK;
}
