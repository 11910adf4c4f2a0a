/* Synthesis: a person's level walk played at a slope through the runtime, so the tool and an
 * engine can never disagree. The root's travel and heading, removed for the statistics, are
 * put back here. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/synth.h"
#include "slopewalk/offline/motion.h"
#include "eval/plant.h"
#include "io/error_internal.h"
#include "motion/root_layout.h"

/* The runtime's own layout check on the skeleton: SW_OK, or the first difference in why. */
static sw_result check_layout(const sw_model *model, const sw_skeleton *s, char *why, size_t size) {
    sw_layout layout;
    void *memory;
    sw_result r = sw_skeleton_layout(s, &layout, &memory);
    if (r != SW_OK) {
        snprintf(why, size, "%s", sw_result_string(r));
        return r;
    }
    sw_layout_mismatch mismatch;
    r = sw_model_check_layout(model, (size_t)s->channel_count, &layout, &mismatch);
    snprintf(why, size, "%s", mismatch.message);
    free(memory);
    return r;
}

/* The model retargeted onto the walk's skeleton, loaded as an engine would load its file. */
static sw_result retarget(const sw_model *model, const sw_bvh *level, const sw_synth_options *o, const char *name,
                          sw_model **out, int *out_roles, sw_error *err) {
    sw_retarget_options ro = {0};
    ro.character_map = o->map;
    ro.model_map = o->model_map;
    ro.character_rest = o->rest_pose;
    ro.character_name = name;
    sw_retarget rt;
    sw_result r = sw_retarget_model(model, &level->skeleton, &ro, &rt, err);
    if (r != SW_OK) return r;
    r = sw_model_from_data(&rt.data, NULL, out, err);
    *out_roles = rt.transferred_joints;
    sw_retarget_free(&rt);
    return r;
}

/* The options with defaults, the skeleton against the model's (the model retargeted onto it
 * into *own_model when they differ), the root's layout and the feet (the left one is looked
 * for only when the IK needs it; -1 otherwise). */
static sw_result check_input(const sw_model *model, const sw_bvh *level, sw_synth_options *o, const char *name,
                             sw__root_layout *root, int out_feet[2], sw_model **own_model, int *roles, sw_error *err) {
    if (o->cycles == 0) o->cycles = 4;
    if (!isfinite(o->slope) || o->cycles < 1 || o->cycles > 1000 || !(o->extrapolation == 0 || o->extrapolation >= 1)) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, name, 0, 0,
                      "the slope must be finite, cycles 1 to 1000 and the extrapolation factor >= 1");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    char why[SW_LAYOUT_MESSAGE_MAX];
    sw_result r = check_layout(model, &level->skeleton, why, sizeof why);
    if (r == SW_ERROR_LAYOUT_MISMATCH && !o->strict_layout) r = retarget(model, level, o, name, own_model, roles, err);
    else if (r != SW_OK) sw__error_set(err, r, name, 0, 0, "the skeleton is not the model's: %s", why);
    if (r != SW_OK) return r;
    const sw_skeleton *s = &level->skeleton;
    if (!sw__root_layout_of(&s->joints[0], root)) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, name, 0, 0,
                      "the root needs one position and one rotation channel of each axis");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    out_feet[0] = o->right_foot ? sw_skeleton_find_joint(s, o->right_foot) : sw_skeleton_find_foot(s, 1);
    if (out_feet[0] <= 0) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, name, 0, 0, "no right foot joint found; name it with --right-foot");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    out_feet[1] = -1;
    if (!o->no_ik) {
        out_feet[1] = o->left_foot ? sw_skeleton_find_joint(s, o->left_foot) : sw_skeleton_find_foot(s, 0);
        if (out_feet[1] <= 0 || out_feet[1] == out_feet[0]) {
            sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, name, 0, 0,
                          "no left foot joint found for the foot IK; name it with --left-foot (or turn the IK off)");
            return SW_ERROR_INVALID_ARGUMENT;
        }
    }
    return SW_OK;
}

/* The character that plays the level cycle at o->slope, through the runtime; with the IK,
 * bound with the input's feet and its bone lengths scaled as its root is (`scale`, the
 * model's leg over the input's), the units the cycle is in. */
static sw_result bind(const sw_model *model, const sw_level_cycle *cycle, const sw_skeleton *s, const int feet[2],
                      double scale, const sw_synth_options *o, const char *name, sw_character **out, sw_error *err) {
    sw_walk_desc walk = sw_level_cycle_walk_desc(cycle);
    if (cycle->frame_count > SW_WALK_MAX_FRAMES) {
        sw__error_set(err, SW_ERROR_LIMIT_EXCEEDED, name, 0, 0,
                      "the level cycle has %d frames, more than the runtime binds (SW_WALK_MAX_FRAMES, %d); "
                      "resample the clip to a lower frame rate", cycle->frame_count, SW_WALK_MAX_FRAMES);
        return SW_ERROR_LIMIT_EXCEEDED;
    }
    float *offsets = NULL;
    if (!o->no_ik) {
        offsets = malloc((size_t)s->joint_count * 3 * sizeof *offsets);
        if (!offsets) {
            sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, name, 0, 0, "out of memory");
            return SW_ERROR_OUT_OF_MEMORY;
        }
        for (int j = 0; j < s->joint_count; j++)
            for (int k = 0; k < 3; k++) offsets[3 * j + k] = (float)(s->joints[j].offset[k] * scale);
        walk.size = sizeof walk;
        walk.joint_offsets = offsets;
        walk.right_foot = feet[0];
        walk.left_foot = feet[1];
    }
    sw_character_desc cd = {0};
    cd.bind = &walk;
    cd.extrapolation = (float)o->extrapolation;
    cd.limits = o->limits;
    cd.start_slope = (float)o->slope;
    sw_result r = sw_character_create(model, &cd, out);
    free(offsets);
    if (r != SW_OK) sw__error_set(err, r, name, 0, 0, "the runtime cannot bind this walk: %s", sw_result_string(r));
    return r;
}

/* What puts a posed frame back on the input's ground: the travel preparation removed (the
 * stride kept, so over a longer cycle the root moves more slowly), the heading, and the
 * character's scale. */
typedef struct travel_back {
    const sw_cycle_travel *travel;
    sw__root_layout root;
    double speed_ratio, scale, frame_time;
    double rise; /* tan(slope) for a walk that travels: its root climbs with its travel; 0 on a treadmill */
    double cos_h, sin_h, turn[3][3];
    double previous[3]; /* the last frame's root angles, for continuity */
} travel_back;

/* Where the character's origin stands at frame f in the heading frame (the travel put back,
 * before the heading), in the model's units: the IK's world. */
static void travel_at(const travel_back *tb, int f, double out[3]) {
    const sw_cycle_travel *tr = tb->travel;
    double t = f * tb->frame_time;
    out[0] = tr->velocity[0] * tb->speed_ratio * t + tr->offset[0];
    out[2] = tr->velocity[2] * tb->speed_ratio * t + tr->offset[2];
    out[1] = out[2] * tb->rise;
}

static void put_travel_back(travel_back *tb, int f, double *row) {
    const sw_cycle_travel *tr = tb->travel;
    const sw__root_layout *root = &tb->root;
    double travel[3];
    travel_at(tb, f, travel);
    double px = row[root->pos[0]] + travel[0], pz = row[root->pos[2]] + travel[2];
    /* back to the input's heading: the inverse of prepare's turn by -heading */
    row[root->pos[0]] = (tb->cos_h * px + tb->sin_h * pz) / tb->scale;
    row[root->pos[1]] = (row[root->pos[1]] + travel[1]) / tb->scale;
    row[root->pos[2]] = (-tb->sin_h * px + tb->cos_h * pz) / tb->scale;
    if (tr->heading_deg == 0.0) return;
    double angles[3] = {row[root->rot[0]], row[root->rot[1]], row[root->rot[2]]}, m[3][3], w[3][3];
    sw_euler_to_rotation(angles, root->order, m);
    for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++) w[a][b] = tb->turn[a][0] * m[0][b] + tb->turn[a][1] * m[1][b] + tb->turn[a][2] * m[2][b];
    double near[3] = {f ? tb->previous[0] : angles[0], f ? tb->previous[1] : angles[1] + tr->heading_deg,
                      f ? tb->previous[2] : angles[2]};
    double back[3];
    sw_rotation_to_euler((const double(*)[3])w, root->order, near, back);
    for (int k = 0; k < 3; k++) row[root->rot[k]] = tb->previous[k] = back[k];
}

sw_result sw_synth(const sw_model *model, const sw_bvh *level, const sw_synth_options *options, sw_bvh *out,
                   sw_synth_result *result, sw_error *err) {
    sw__error_clear(err);
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    sw_synth_options o = options ? *options : (sw_synth_options){0};
    const char *name = o.name ? o.name : "<bvh>";
    if (!model || !level) return SW_ERROR_INVALID_ARGUMENT;
    travel_back tb = {0};
    int feet[2], roles = 0;
    sw_model *own_model = NULL;
    sw_result r = check_input(model, level, &o, name, &tb.root, feet, &own_model, &roles, err);
    if (r != SW_OK) {
        sw_model_destroy(own_model);
        return r;
    }
    if (own_model) model = own_model;
    const sw_skeleton *s = &level->skeleton;
    /* The model's numbers are on its common character: scale this character's root travel
     * onto it, and back on the way out. */
    tb.scale = sw_root_scale_to_model(model, s, feet[0]);
    sw_cycle_options co = {o.right_foot, o.left_foot, 0, name, o.right_contacts, o.right_contact_count};
    sw_level_cycle found = {0};
    const sw_level_cycle *cycle = o.cycle;
    if (!cycle) {
        r = sw_level_cycle_from_bvh(level, &co, tb.scale, &found, err);
        cycle = &found;
    } else if (cycle->frame_count < 3 || !cycle->values) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, name, 0, 0, "the given level cycle is empty");
        r = SW_ERROR_INVALID_ARGUMENT;
    }
    sw_character *ch = NULL;
    if (r == SW_OK) r = bind(model, cycle, s, feet, tb.scale, &o, name, &ch, err);
    sw__plant plant = {0};
    if (r == SW_OK && !o.no_ik && (r = sw__plant_init(s, feet[0], feet[1], name, &plant, err)) != SW_OK)
        sw_character_destroy(ch);
    if (r != SW_OK) {
        sw_level_cycle_free(&found);
        sw_model_destroy(own_model);
        return r;
    }
    sw_character_state state;
    sw_character_get_state(ch, &state);
    double own = (cycle->frame_count - 1) / cycle->frame_rate, period = state.cycle_duration;
    /* Whole cycles without the closing frame, so the clip loops seamlessly: at slope 0 the
     * frames are the input cycle's frames 0..N-2, cycles times over. */
    int frames = (int)floor(o.cycles * period * cycle->frame_rate + 0.5);
    if (frames < 2) frames = 2;
    if (frames > SW_BVH_MAX_FRAMES) frames = SW_BVH_MAX_FRAMES;
    r = sw_bvh_create(s, frames, level->frame_time, out);
    float *pose = malloc((size_t)s->channel_count * sizeof *pose);
    if (r != SW_OK || !pose) {
        free(pose);
        sw__plant_free(&plant);
        sw_bvh_free(out);
        sw_character_destroy(ch);
        sw_level_cycle_free(&found);
        sw_model_destroy(own_model);
        sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, name, 0, 0, "out of memory for %d frames", frames);
        return SW_ERROR_OUT_OF_MEMORY;
    }
    tb.travel = &cycle->travel;
    tb.speed_ratio = own / period;
    tb.frame_time = level->frame_time;
    const double pi = 3.14159265358979323846, heading = cycle->travel.heading_deg;
    tb.rise = cycle->travel.treadmill ? 0.0 : tan((double)state.slope * pi / 180.0);
    tb.cos_h = cos(heading * pi / 180.0);
    tb.sin_h = sin(heading * pi / 180.0);
    double yaw[3] = {0.0, heading, 0.0};
    sw_euler_to_rotation(yaw, SW_ORDER_ZXY, tb.turn);
    /* The IK's world: the heading frame, the character at its travel; on a treadmill its belt,
     * which carries the character forward by the root motion under a fixed root. */
    double belt[3] = {0.0, 0.0, 0.0};
    for (int f = 0; f < frames && r == SW_OK; f++) {
        if (f > 0) sw_character_update(ch, (float)level->frame_time, (float)o.slope);
        sw_character_pose(ch, pose, (size_t)s->channel_count);
        double *row = out->values + (size_t)f * (size_t)s->channel_count;
        for (int c = 0; c < s->channel_count; c++) row[c] = pose[c];
        if (!o.no_ik) {
            double origin[3];
            travel_at(&tb, f, origin);
            if (cycle->travel.treadmill) {
                float step[3];
                sw_character_root_motion(ch, step);
                for (int k = 0; k < 3; k++) origin[k] = belt[k] += (double)step[k];
            }
            r = sw__plant_frame(&plant, ch, (double)state.slope, origin, row);
            if (r != SW_OK)
                sw__error_set(err, r, name, 0, 0, "the foot IK failed at frame %d: %s", f, sw_result_string(r));
        }
        put_travel_back(&tb, f, row);
    }
    sw__plant_free(&plant);
    if (r != SW_OK) {
        free(pose);
        sw_bvh_free(out);
        sw_character_destroy(ch);
        sw_level_cycle_free(&found);
        sw_model_destroy(own_model);
        return r;
    }
    sw_character_get_state(ch, &state);
    if (result) {
        result->slope_used = state.slope;
        result->clamped = state.clamped;
        result->own_duration = own;
        result->cycle_duration = state.cycle_duration;
        result->frames = frames;
        result->ground_speed = (double)state.root_speed / tb.scale;
        result->planted = !o.no_ik;
        result->retargeted = own_model != NULL;
        result->roles = roles;
    }
    free(pose);
    sw_character_destroy(ch);
    sw_level_cycle_free(&found);
    sw_model_destroy(own_model);
    return SW_OK;
}
