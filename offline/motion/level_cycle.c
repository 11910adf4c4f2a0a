/* A character's level cycle from a BVH clip: the runtime's input (sw_walk_desc). */
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/motion.h"
#include "io/error_internal.h"

void sw_level_cycle_free(sw_level_cycle *cycle) {
    if (!cycle) return;
    free(cycle->values);
    free(cycle->layout_memory);
    memset(cycle, 0, sizeof *cycle);
}

sw_result sw_level_cycle_from_bvh(const sw_bvh *bvh, const sw_cycle_options *options, double root_scale,
                                  sw_level_cycle *out, sw_error *err) {
    sw__error_clear(err);
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    if (!bvh || !(root_scale > 0)) return SW_ERROR_INVALID_ARGUMENT;
    sw_gait gait;
    sw_result r = sw_gait_find(bvh, options, &gait, err);
    if (r != SW_OK) return r;
    int chosen = 0;
    r = sw_gait_representative(bvh, &gait, NULL, &chosen, err);
    if (r != SW_OK) {
        sw_gait_free(&gait);
        return r;
    }
    const int C = bvh->skeleton.channel_count;
    int first = gait.contacts[chosen], last = gait.contacts[chosen + 1];
    out->cycle_count = gait.contact_count - 1;
    sw_gait_free(&gait);
    int n = last - first + 1;
    double *cycle = malloc((size_t)n * (size_t)C * sizeof *cycle);
    out->values = malloc((size_t)n * (size_t)C * sizeof *out->values);
    r = sw_skeleton_layout(&bvh->skeleton, &out->layout, &out->layout_memory);
    if (!cycle || !out->values || r != SW_OK) {
        free(cycle);
        sw_level_cycle_free(out);
        sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, options && options->name ? options->name : "", 0, 0, "out of memory");
        return SW_ERROR_OUT_OF_MEMORY;
    }
    memcpy(cycle, bvh->values + (size_t)first * (size_t)C, (size_t)n * (size_t)C * sizeof *cycle);
    const sw_joint *root = &bvh->skeleton.joints[0];
    if (root_scale != 1.0)
        for (int f = 0; f < n; f++)
            for (int c = 0; c < root->channel_count; c++)
                if (root->channels[c] <= SW_CHANNEL_ZPOSITION) cycle[(size_t)f * (size_t)C + (size_t)c] *= root_scale;
    r = sw_cycle_prepare(&bvh->skeleton, cycle, n, bvh->frame_time, NULL, options, cycle, &out->travel, err);
    if (r != SW_OK) {
        free(cycle);
        sw_level_cycle_free(out);
        return r;
    }
    for (size_t i = 0; i < (size_t)n * (size_t)C; i++) out->values[i] = (float)cycle[i];
    free(cycle);
    out->frame_count = n;
    out->channel_count = C;
    out->frame_rate = 1.0 / bvh->frame_time;
    out->first_frame = first;
    return SW_OK;
}

sw_walk_desc sw_level_cycle_walk_desc(const sw_level_cycle *cycle) {
    sw_walk_desc d = {0};
    d.cycle = cycle->values;
    d.channel_count = (size_t)cycle->channel_count;
    d.frame_count = cycle->frame_count;
    d.frame_rate = (float)cycle->frame_rate;
    d.ground_speed = (float)cycle->travel.ground_speed;
    d.layout = &cycle->layout;
    return d;
}
