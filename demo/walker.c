/* walker.c - one person's level walk played by the runtime, as joint world positions.
 *
 * load:   the BVH -> its representative level cycle (sw_level_cycle_from_bvh), the root's
 *         travel scaled onto the model's character as the synth tool does;
 * create: sw_character_create binds that cycle to the model (one DTW), with the person's feet
 *         and bone lengths for the foot IK;
 * update: sw_character_update(dt, slope) -> sw_character_pose -> sw_fk_frame, or, standing on
 *         a ground, sw_character_pose_quat -> sw_character_foot_ik (each foot's ground sampled
 *         where the last frame left it) -> the same forward kinematics on the rotations. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "demo.h"



sw_result demo_person_load(const sw_model *model, const char *path, demo_person *out) {
    memset(out, 0, sizeof *out);
    const char *base = strrchr(path, '/');
    snprintf(out->name, sizeof out->name, "%s", base ? base + 1 : path);
    sw_error err;
    sw_result r = sw_bvh_read_file_oriented(path, NULL, SW_UP_UNKNOWN, &out->bvh, NULL, &err);
    if (r != SW_OK) {
        sw_error_print(&err, stderr);
        return r;
    }
    const sw_skeleton *s = &out->bvh.skeleton;
    sw_layout layout;
    void *memory;
    sw_layout_mismatch mismatch = {0};
    r = sw_skeleton_layout(s, &layout, &memory);
    if (r == SW_OK) {
        r = sw_model_check_layout(model, (size_t)s->channel_count, &layout, &mismatch);
        free(memory);
    }
    if (r == SW_ERROR_LAYOUT_MISMATCH) { /* another skeleton: the model moved onto it */
        sw_retarget rt;
        r = sw_retarget_model(model, s, &(sw_retarget_options){.character_name = path}, &rt, &err);
        if (r == SW_OK) r = sw_model_from_data(&rt.data, NULL, &out->own_model, &err);
        sw_retarget_free(&rt);
        if (r != SW_OK) {
            sw_error_print(&err, stderr);
            sw_bvh_free(&out->bvh);
            return r;
        }
        fprintf(stderr, "%s: not the model's skeleton; the model is retargeted onto it\n", path);
        model = out->own_model;
    }
    int foot = sw_skeleton_find_foot(s, 1);
    if (r != SW_OK || foot <= 0) {
        fprintf(stderr, "%s: not the model's skeleton: %s\n", path,
                r != SW_OK ? mismatch.message : "no right foot joint found");
        demo_person_free(out);
        return r != SW_OK ? r : SW_ERROR_INVALID_ARGUMENT;
    }
    out->root_scale = sw_root_scale_to_model(model, s, foot);
    out->feet[0] = foot;
    out->feet[1] = sw_skeleton_find_foot(s, 0);
    for (int k = 0; k < 3; k++) out->root_pos[k] = -1;
    for (int c = 0; c < s->joints[0].channel_count; c++)
        if ((int)s->joints[0].channels[c] < 3) out->root_pos[s->joints[0].channels[c]] = s->joints[0].first_channel + c;
    sw_cycle_options co = {NULL, NULL, 0, out->name};
    r = sw_level_cycle_from_bvh(&out->bvh, &co, out->root_scale, &out->cycle, &err);
    if (r != SW_OK) {
        sw_error_print(&err, stderr);
        demo_person_free(out);
    }
    return r;
}

void demo_person_free(demo_person *p) {
    sw_level_cycle_free(&p->cycle);
    sw_bvh_free(&p->bvh);
    sw_model_destroy(p->own_model);
    p->own_model = NULL;
}

sw_result demo_walker_create(const sw_model *model, const demo_person *person, const demo_walker_options *o,
                             demo_walker *out) {
    memset(out, 0, sizeof *out);
    out->person = person;
    if (person->own_model) model = person->own_model;
    sw_walk_desc bind = sw_level_cycle_walk_desc(&person->cycle);
    const sw_skeleton *s = &person->bvh.skeleton;
    /* the legs for the foot IK: the person's bones scaled as its root is, onto the model */
    float *offsets = malloc((size_t)s->joint_count * 3 * sizeof *offsets);
    if (!offsets) return SW_ERROR_OUT_OF_MEMORY;
    for (int j = 0; j < s->joint_count; j++)
        for (int k = 0; k < 3; k++) offsets[3 * j + k] = (float)(s->joints[j].offset[k] * person->root_scale);
    if (person->feet[1] > 0) {
        bind.size = sizeof bind;
        bind.joint_offsets = offsets;
        bind.right_foot = person->feet[0];
        bind.left_foot = person->feet[1];
    }
    sw_character_desc cd = {0};
    cd.bind = &bind;
    cd.smoothing_time = o->smoothing_time;
    cd.limits = o->limits;
    cd.start_phase = o->start_phase;
    cd.start_slope = o->start_slope;
    sw_result r = sw_character_create(model, &cd, &out->ch);
    free(offsets);
    if (r != SW_OK) {
        fprintf(stderr, "%s: the runtime cannot bind this walk: %s\n", person->name, sw_result_string(r));
        return r;
    }
    out->pose = malloc((size_t)s->channel_count * sizeof *out->pose);
    out->frame = malloc((size_t)s->channel_count * sizeof *out->frame);
    out->world = malloc((size_t)s->joint_count * sizeof *out->world);
    out->rotations = malloc((size_t)s->joint_count * 4 * sizeof *out->rotations);
    if (!out->pose || !out->frame || !out->world || !out->rotations) {
        demo_walker_destroy(out);
        return SW_ERROR_OUT_OF_MEMORY;
    }
    demo_walker_update(out, 0, o->start_slope, NULL);
    return SW_OK;
}

void demo_walker_destroy(demo_walker *w) {
    sw_character_destroy(w->ch);
    free(w->pose);
    free(w->frame);
    free(w->world);
    free(w->rotations);
    memset(w, 0, sizeof *w);
}

/* The ground a foot stands on, sampled at (x, z) (the person's units), for the IK (the model's). */
static void sample_ground(const demo_ground *g, float x, float z, float scale, sw_ground *out) {
    vec3 n;
    float y;
    if (g->terrain) {
        y = demo_terrain_height(g->terrain, x, z);
        demo_terrain_normal(g->terrain, x, z, n);
    } else {
        float a = g->slope * 3.14159265f / 180.0f;
        n[0] = 0, n[1] = cosf(a), n[2] = -sinf(a);
        y = g->origin[1] + (z - g->origin[2]) * tanf(a);
    }
    out->point[0] = x * scale, out->point[1] = y * scale, out->point[2] = z * scale;
    for (int k = 0; k < 3; k++) out->normal[k] = n[k];
}

/* Joint placements relative to the origin from local rotations and the root's position (the
 * model's units; the person's skeleton is drawn, so positions come back in its units). */
static void quat_fk(const sw_skeleton *s, const float *rotations, const float root[3], float scale, sw_joint_world *out) {
    for (int j = 0; j < s->joint_count; j++) {
        const sw_joint *joint = &s->joints[j];
        versor local = {rotations[4 * j], rotations[4 * j + 1], rotations[4 * j + 2], rotations[4 * j + 3]}, world;
        vec3 p = {(float)joint->offset[0], (float)joint->offset[1], (float)joint->offset[2]};
        if (j == 0) {
            glm_quat_copy(local, world);
            for (int k = 0; k < 3; k++) p[k] += root[k] / scale;
        } else {
            const sw_joint_world *parent = &out[joint->parent];
            versor pq = {parent->rotation[0], parent->rotation[1], parent->rotation[2], parent->rotation[3]};
            glm_quat_mul(pq, local, world);
            glm_quat_rotatev(pq, p, p);
            for (int k = 0; k < 3; k++) p[k] += parent->position[k];
        }
        for (int k = 0; k < 3; k++) out[j].position[k] = out[j].end_site[k] = p[k];
        for (int k = 0; k < 4; k++) out[j].rotation[k] = world[k];
        if (joint->has_end_site) {
            vec3 e = {(float)joint->end_site[0], (float)joint->end_site[1], (float)joint->end_site[2]};
            glm_quat_rotatev(world, e, e);
            for (int k = 0; k < 3; k++) out[j].end_site[k] = p[k] + e[k];
        }
    }
}

/* The foot IK on the ground: each foot's ground sampled where the last frame left the foot
 * (under the origin on the first), the character at the ground's origin, facing +Z. Returns 0
 * when the walk cannot (no legs), and the caller poses it as without. */
static int plant(demo_walker *w, const demo_ground *g) {
    const demo_person *p = w->person;
    const sw_skeleton *s = &p->bvh.skeleton;
    const float scale = (float)p->root_scale;
    float root[3];
    sw_character_pose_quat(w->ch, w->rotations, (size_t)s->joint_count * 4, root);
    sw_foot_ik_input in = {0};
    in.size = sizeof in;
    in.weight = 1.0f;
    for (int k = 0; k < 3; k++) in.root_position[k] = g->origin[k] * scale;
    for (int f = 0; f < 2; f++) {
        float x = w->planted ? w->feet.foot_position[f][0] / scale : g->origin[0];
        float z = w->planted ? w->feet.foot_position[f][2] / scale : g->origin[2];
        sample_ground(g, x, z, scale, &in.ground[f]);
    }
    if (sw_character_foot_ik(w->ch, &in, w->rotations, (size_t)s->joint_count * 4, root, &w->feet) != SW_OK) return 0;
    quat_fk(s, w->rotations, root, scale, w->world);
    w->planted = 1;
    return 1;
}

void demo_walker_update(demo_walker *w, float dt, float slope, const demo_ground *ground) {
    const demo_person *p = w->person;
    const sw_skeleton *s = &p->bvh.skeleton;
    sw_character_update(w->ch, dt, slope);
    if (ground && plant(w, ground)) return;
    w->planted = 0;
    sw_character_pose(w->ch, w->pose, (size_t)s->channel_count);
    for (int c = 0; c < s->channel_count; c++) w->frame[c] = w->pose[c];
    for (int k = 0; k < 3; k++)
        if (p->root_pos[k] >= 0) w->frame[p->root_pos[k]] /= p->root_scale;
    sw_fk_frame(s, w->frame, w->world);
}

void demo_walker_state(const demo_walker *w, sw_character_state *out) {
    sw_character_get_state(w->ch, out);
    out->root_speed /= (float)w->person->root_scale;
}

float demo_walker_lowest(const demo_walker *w, float tan_slope) {
    const sw_skeleton *s = &w->person->bvh.skeleton;
    float low = INFINITY, zr = w->world[0].position[2];
    for (int j = 0; j < s->joint_count; j++) {
        const float *p = w->world[j].position, *e = w->world[j].end_site;
        low = fminf(low, p[1] - (p[2] - zr) * tan_slope);
        if (s->joints[j].has_end_site) low = fminf(low, e[1] - (e[2] - zr) * tan_slope);
    }
    return low;
}
