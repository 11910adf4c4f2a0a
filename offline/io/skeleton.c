/* Skeletons and BVH containers: creation, copies, look-ups. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/bvh.h"


const char *sw_channel_type_name(sw_channel_type type) {
    static const char *const names[] = {"Xposition", "Yposition", "Zposition",
                                        "Xrotation", "Yrotation", "Zrotation"};
    if ((unsigned)type >= SW_CHANNEL_TYPE_COUNT_) return "?";
    return names[type];
}

int sw_skeleton_valid(const sw_skeleton *s) {
    if (!s || !s->joints || s->joint_count <= 0 || s->joint_count > SW_BVH_MAX_JOINTS) return 0;
    int channels = 0;
    for (int j = 0; j < s->joint_count; j++) {
        const sw_joint *joint = &s->joints[j];
        if ((j == 0) != (joint->parent < 0) || joint->parent >= j) return 0;
        if (joint->channel_count < 0 || joint->channel_count > 6 || joint->first_channel != channels) return 0;
        for (int c = 0; c < joint->channel_count; c++)
            if ((unsigned)joint->channels[c] >= SW_CHANNEL_TYPE_COUNT_) return 0;
        channels += joint->channel_count;
    }
    return channels == s->channel_count;
}

double sw_skeleton_leg_length(const sw_skeleton *s, int foot) {
    if (!s || !s->joints || foot <= 0 || foot >= s->joint_count) return 0.0;
    double length = 0.0;
    for (int j = foot; j > 0; j = s->joints[j].parent) {
        const double *o = s->joints[j].offset;
        length += sqrt(o[0] * o[0] + o[1] * o[1] + o[2] * o[2]);
    }
    return length;
}

double sw_root_scale_to_model(const sw_model *model, const sw_skeleton *skeleton, int foot) {
    double mine = sw_skeleton_leg_length(skeleton, foot), theirs = 0.0;
    sw_model_joint mj;
    for (int j = foot; j > 0 && sw_model_get_joint(model, j, &mj) == SW_OK; j = mj.parent)
        theirs += sqrt(mj.offset[0] * mj.offset[0] + mj.offset[1] * mj.offset[1] + mj.offset[2] * mj.offset[2]);
    return mine > 0.0 && theirs > 0.0 ? theirs / mine : 1.0;
}

int sw_skeleton_find_joint(const sw_skeleton *skeleton, const char *name) {
    if (!skeleton || !name) return -1;
    for (int i = 0; i < skeleton->joint_count; i++)
        if (strcmp(skeleton->joints[i].name, name) == 0) return i;
    return -1;
}

int sw_joint_rotation_order(const sw_joint *joint, sw_rotation_order *out_order) {
    if (!joint) return 0;
    int axes[3], n = 0;
    for (int c = 0; c < joint->channel_count; c++) {
        sw_channel_type t = joint->channels[c];
        if (t < SW_CHANNEL_XROTATION || t > SW_CHANNEL_ZROTATION) continue;
        if (n == 3) return 0;
        axes[n++] = (int)(t - SW_CHANNEL_XROTATION);
    }
    if (n != 3 || axes[0] == axes[1] || axes[1] == axes[2] || axes[0] == axes[2]) return 0;
    for (int o = 0; o < SW_ORDER_COUNT_; o++) {
        int oa[3];
        sw_rotation_order_axes((sw_rotation_order)o, oa);
        if (oa[0] == axes[0] && oa[1] == axes[1] && oa[2] == axes[2]) {
            if (out_order) *out_order = (sw_rotation_order)o;
            return 1;
        }
    }
    return 0;
}

sw_result sw_skeleton_layout(const sw_skeleton *skeleton, sw_layout *out, void **out_memory) {
    if (!out || !out_memory) return SW_ERROR_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    *out_memory = NULL;
    if (!sw_skeleton_valid(skeleton)) return SW_ERROR_INVALID_ARGUMENT;
    /* One block: the name pointers, the parents, the names, the channel counts and types. */
    const size_t J = (size_t)skeleton->joint_count, C = (size_t)skeleton->channel_count;
    unsigned char *block = malloc(J * (sizeof(char *) + sizeof(int) + SW_NAME_MAX + 1) + C);
    if (!block) return SW_ERROR_OUT_OF_MEMORY;
    const char **names = (const char **)(void *)block;
    int *parents = (int *)(void *)(block + J * sizeof(char *));
    char *text = (char *)(parents + J);
    uint8_t *counts = (uint8_t *)(text + J * SW_NAME_MAX), *types = counts + J;
    for (size_t j = 0; j < J; j++) {
        const sw_joint *joint = &skeleton->joints[j];
        memcpy(text + j * SW_NAME_MAX, joint->name, SW_NAME_MAX);
        names[j] = text + j * SW_NAME_MAX;
        parents[j] = joint->parent;
        counts[j] = (uint8_t)joint->channel_count;
        for (int k = 0; k < joint->channel_count; k++) types[joint->first_channel + k] = (uint8_t)joint->channels[k];
    }
    out->joint_count = J;
    out->joint_names = names;
    out->joint_parents = parents;
    out->joint_channel_counts = counts;
    out->channel_types = types;
    *out_memory = block;
    return SW_OK;
}

sw_result sw_skeleton_copy(const sw_skeleton *src, sw_skeleton *out) {
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    if (!src || src->joint_count <= 0 || src->joint_count > SW_BVH_MAX_JOINTS || !src->joints)
        return SW_ERROR_INVALID_ARGUMENT;
    out->joints = malloc((size_t)src->joint_count * sizeof *out->joints);
    if (!out->joints) return SW_ERROR_OUT_OF_MEMORY;
    memcpy(out->joints, src->joints, (size_t)src->joint_count * sizeof *out->joints);
    out->joint_count = src->joint_count;
    out->channel_count = src->channel_count;
    return SW_OK;
}

void sw_skeleton_free(sw_skeleton *skeleton) {
    if (!skeleton) return;
    free(skeleton->joints);
    memset(skeleton, 0, sizeof *skeleton);
}

sw_result sw_bvh_create(const sw_skeleton *skeleton, int frame_count, double frame_time, sw_bvh *out) {
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    if (!skeleton || frame_count < 0 || frame_count > SW_BVH_MAX_FRAMES ||
        skeleton->channel_count < 0 || skeleton->channel_count > SW_BVH_MAX_CHANNELS ||
        !(frame_time > 0.0) || frame_time > 1e6)
        return SW_ERROR_INVALID_ARGUMENT;
    size_t values = (size_t)frame_count * (size_t)skeleton->channel_count; /* both capped: no overflow */
    if (values > SW_BVH_MAX_VALUES) return SW_ERROR_INVALID_ARGUMENT;
    sw_result r = sw_skeleton_copy(skeleton, &out->skeleton);
    if (r != SW_OK) return r;
    out->values = calloc(values ? values : 1, sizeof *out->values);
    if (!out->values) {
        sw_skeleton_free(&out->skeleton);
        return SW_ERROR_OUT_OF_MEMORY;
    }
    out->frame_count = frame_count;
    out->frame_time = frame_time;
    return SW_OK;
}

void sw_bvh_free(sw_bvh *bvh) {
    if (!bvh) return;
    sw_skeleton_free(&bvh->skeleton);
    free(bvh->values);
    memset(bvh, 0, sizeof *bvh);
}
