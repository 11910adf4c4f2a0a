/* Forward kinematics: world placement of every joint from one frame of channel values. */
#include <stdlib.h>
#include <string.h>

#include <cglm/cglm.h>

#include "slopewalk/slopewalk_offline.h"

/* The local rotation of a joint: its rotation channels in listed order, R = R1 * R2 * R3.
 * Composing per channel (not through sw_rotation_order) also serves joints with one, two or
 * repeated rotation channels, which BVH allows. */
static void local_transform(const sw_joint *joint, const double *frame, vec3 out_translation,
                            versor out_rotation) {
    for (int k = 0; k < 3; k++) out_translation[k] = (float)joint->offset[k];
    glm_quat_identity(out_rotation);
    for (int c = 0; c < joint->channel_count; c++) {
        double v = frame[joint->first_channel + c];
        sw_channel_type t = joint->channels[c];
        if (t <= SW_CHANNEL_ZPOSITION) {
            out_translation[t - SW_CHANNEL_XPOSITION] += (float)v;
        } else {
            int axis = (int)(t - SW_CHANNEL_XROTATION);
            float half = (float)(v * (GLM_PI / 360.0)); /* degrees to radians, halved */
            versor q = {0.0f, 0.0f, 0.0f, cosf(half)};
            q[axis] = sinf(half);
            glm_quat_mul(out_rotation, q, out_rotation);
        }
    }
}


/* Parents precede children (checked), so one pass from the root outwards suffices. */
static void fk_frame(const sw_skeleton *skeleton, const double *frame, sw_joint_world *out) {
    for (int j = 0; j < skeleton->joint_count; j++) {
        const sw_joint *joint = &skeleton->joints[j];
        vec3 t;
        versor r;
        local_transform(joint, frame, t, r);
        sw_joint_world *w = &out[j];
        if (joint->parent < 0) {
            glm_vec3_copy(t, w->position);
            glm_quat_copy(r, w->rotation);
        } else {
            sw_joint_world *p = &out[joint->parent]; /* cglm takes no const */
            glm_quat_rotatev(p->rotation, t, w->position);
            glm_vec3_add(w->position, p->position, w->position);
            glm_quat_mul(p->rotation, r, w->rotation);
            glm_quat_normalize(w->rotation);
        }
        if (joint->has_end_site) {
            vec3 e = {(float)joint->end_site[0], (float)joint->end_site[1], (float)joint->end_site[2]};
            glm_quat_rotatev(w->rotation, e, w->end_site);
            glm_vec3_add(w->end_site, w->position, w->end_site);
        } else {
            glm_vec3_copy(w->position, w->end_site);
        }
    }
}

sw_result sw_fk_frame(const sw_skeleton *skeleton, const double *frame, sw_joint_world *out) {
    if (!frame || !out || !sw_skeleton_valid(skeleton)) return SW_ERROR_INVALID_ARGUMENT;
    fk_frame(skeleton, frame, out);
    return SW_OK;
}

sw_result sw_fk_bvh(const sw_bvh *bvh, sw_joint_world **out) {
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    *out = NULL;
    if (!bvh || !sw_skeleton_valid(&bvh->skeleton) || bvh->frame_count < 0 ||
        bvh->frame_count > SW_BVH_MAX_FRAMES || (bvh->frame_count > 0 && !bvh->values))
        return SW_ERROR_INVALID_ARGUMENT;
    size_t joints = (size_t)bvh->skeleton.joint_count, channels = (size_t)bvh->skeleton.channel_count;
    size_t count = (size_t)bvh->frame_count * joints; /* both capped: no overflow */
    if (count > SW_FK_MAX_PLACEMENTS) return SW_ERROR_LIMIT_EXCEEDED;
    sw_joint_world *w = malloc((count ? count : 1) * sizeof *w);
    if (!w) return SW_ERROR_OUT_OF_MEMORY;
    for (int f = 0; f < bvh->frame_count; f++)
        fk_frame(&bvh->skeleton, bvh->values + (size_t)f * channels, w + (size_t)f * joints);
    *out = w;
    return SW_OK;
}
