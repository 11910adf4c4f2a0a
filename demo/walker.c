/* walker.c - one person's level walk played by the runtime, as joint world positions.
 *
 * load:   the BVH -> its representative level cycle (sw_level_cycle_from_bvh), the root's
 *         travel scaled onto the model's character as the synth tool does;
 * create: sw_character_create binds that cycle to the model (one DTW);
 * update: sw_character_update(dt, slope) -> sw_character_pose -> sw_fk_frame. */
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
    int foot = sw_skeleton_find_foot(s, 1);
    if (r != SW_OK || foot <= 0) {
        fprintf(stderr, "%s: not the model's skeleton: %s\n", path,
                r != SW_OK ? mismatch.message : "no right foot joint found");
        sw_bvh_free(&out->bvh);
        return r != SW_OK ? r : SW_ERROR_INVALID_ARGUMENT;
    }
    out->root_scale = sw_root_scale_to_model(model, s, foot);
    for (int k = 0; k < 3; k++) out->root_pos[k] = -1;
    for (int c = 0; c < s->joints[0].channel_count; c++)
        if ((int)s->joints[0].channels[c] < 3) out->root_pos[s->joints[0].channels[c]] = s->joints[0].first_channel + c;
    sw_cycle_options co = {NULL, NULL, 0, out->name};
    r = sw_level_cycle_from_bvh(&out->bvh, &co, out->root_scale, &out->cycle, &err);
    if (r != SW_OK) {
        sw_error_print(&err, stderr);
        sw_bvh_free(&out->bvh);
    }
    return r;
}

void demo_person_free(demo_person *p) {
    sw_level_cycle_free(&p->cycle);
    sw_bvh_free(&p->bvh);
}

sw_result demo_walker_create(const sw_model *model, const demo_person *person, const demo_walker_options *o,
                             demo_walker *out) {
    memset(out, 0, sizeof *out);
    out->person = person;
    sw_walk_desc bind = sw_level_cycle_walk_desc(&person->cycle);
    sw_character_desc cd = {0};
    cd.bind = &bind;
    cd.smoothing_time = o->smoothing_time;
    cd.limits = o->limits;
    cd.start_phase = o->start_phase;
    cd.start_slope = o->start_slope;
    sw_result r = sw_character_create(model, &cd, &out->ch);
    if (r != SW_OK) {
        fprintf(stderr, "%s: the runtime cannot bind this walk: %s\n", person->name, sw_result_string(r));
        return r;
    }
    const sw_skeleton *s = &person->bvh.skeleton;
    out->pose = malloc((size_t)s->channel_count * sizeof *out->pose);
    out->frame = malloc((size_t)s->channel_count * sizeof *out->frame);
    out->world = malloc((size_t)s->joint_count * sizeof *out->world);
    if (!out->pose || !out->frame || !out->world) {
        demo_walker_destroy(out);
        return SW_ERROR_OUT_OF_MEMORY;
    }
    demo_walker_update(out, 0, o->start_slope);
    return SW_OK;
}

void demo_walker_destroy(demo_walker *w) {
    sw_character_destroy(w->ch);
    free(w->pose);
    free(w->frame);
    free(w->world);
    memset(w, 0, sizeof *w);
}

void demo_walker_update(demo_walker *w, float dt, float slope) {
    const demo_person *p = w->person;
    const sw_skeleton *s = &p->bvh.skeleton;
    sw_character_update(w->ch, dt, slope);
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
