/* Forward kinematics: world placement of every joint from one frame of channel values. One
 * computation, in double with rotation matrices (fk_internal.h); the public calls round it to
 * plain floats. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/motion.h"
#include "motion/fk_internal.h"

#define RAD (3.14159265358979323846 / 180.0)

static m3 identity(void) {
    m3 r;
    memset(&r, 0, sizeof r);
    r.a[0][0] = r.a[1][1] = r.a[2][2] = 1.0;
    return r;
}

/* m = m x R, R the right-handed rotation by (c, s) = (cos, sin) of an angle about `axis`: only
 * the two columns R turns change, each entry the sum m3_mul would form, without its zero
 * terms. */
static void turn_columns(m3 *m, int axis, double c, double s) {
    int i = (axis + 1) % 3, j = (axis + 2) % 3;
    for (int r = 0; r < 3; r++) {
        double a = m->a[r][i], b = m->a[r][j];
        m->a[r][i] = a * c + b * s;
        m->a[r][j] = a * -s + b * c;
    }
}

void sw__fk_place(const sw_joint *joint, const double *frame, const sw__fk_state *parent, sw__fk_state *out) {
    /* The local transform. Composing per channel (not through sw_rotation_order) also serves
     * joints with one, two or repeated rotation channels, which BVH allows. A position channel
     * replaces its component of OFFSET, as Blender's and assimp's importers read it (the
     * channel is the joint's translation, not an addition to it; docs/bvh.md). */
    double t[3] = {joint->offset[0], joint->offset[1], joint->offset[2]};
    m3 local = identity();
    for (int c = 0; c < joint->channel_count; c++) {
        double v = frame[joint->first_channel + c];
        sw_channel_type type = joint->channels[c];
        if (type >= SW_CHANNEL_XROTATION && type <= SW_CHANNEL_ZROTATION) {
            double angle = v * RAD;
            turn_columns(&local, (int)(type - SW_CHANNEL_XROTATION), cos(angle), sin(angle));
        } else if ((unsigned)type <= SW_CHANNEL_ZPOSITION) {
            t[type] = v;
        }
    }
    if (!parent) { /* the root: placed from the identity */
        memcpy(out->position, t, sizeof t);
        out->rotation = local;
        return;
    }
    double moved[3];
    m3_apply(&parent->rotation, 0, t, moved);
    for (int k = 0; k < 3; k++) out->position[k] = parent->position[k] + moved[k];
    out->rotation = m3_mul(&parent->rotation, &local);
}

void sw__fk_rest_frame(const sw_skeleton *skeleton, double *frame) {
    for (int i = 0; i < skeleton->joint_count; i++) {
        const sw_joint *j = &skeleton->joints[i];
        for (int c = 0; c < j->channel_count; c++) {
            int t = (int)j->channels[c];
            frame[j->first_channel + c] = t <= SW_CHANNEL_ZPOSITION ? j->offset[t] : 0.0;
        }
    }
}

void sw__fk_joint(const sw_skeleton *skeleton, const double *frame, int joint, sw__fk_state *out) {
    int chain[SW_BVH_MAX_JOINTS], n = 0;
    for (int j = joint; j >= 0 && n < SW_BVH_MAX_JOINTS; j = skeleton->joints[j].parent) chain[n++] = j;
    sw__fk_place(&skeleton->joints[chain[n - 1]], frame, NULL, out);
    for (int q = n - 2; q >= 0; q--) {
        sw__fk_state parent = *out;
        sw__fk_place(&skeleton->joints[chain[q]], frame, &parent, out);
    }
}

/* A rotation matrix as plain float quaternion, w >= 0 (unit to about 1e-15 already, far
 * below float's precision). */
static void matrix_to_quat(const m3 *m, float out[4]) {
    double q[4];
    m3_to_quat(m, q);
    for (int k = 0; k < 4; k++) out[k] = (float)q[k];
}

/* The joints whose double placement one sw_fk_frame call keeps on the stack (12 KB): more than
 * any capture in use (CMU 31-43 joints, the generator's 21, Mixamo's up to 65). A joint past
 * them is placed down its chain from the root instead, which gives the same numbers. */
#define KEPT_JOINTS 128

/* Parents precede children (checked), so one pass from the root outwards suffices. */
static void fk_frame(const sw_skeleton *skeleton, const double *frame, sw_joint_world *out) {
    sw__fk_state kept[KEPT_JOINTS];
    for (int j = 0; j < skeleton->joint_count; j++) {
        const sw_joint *joint = &skeleton->joints[j];
        sw__fk_state st;
        if (joint->parent < 0) sw__fk_place(joint, frame, NULL, &st);
        else if (joint->parent < KEPT_JOINTS) sw__fk_place(joint, frame, &kept[joint->parent], &st);
        else sw__fk_joint(skeleton, frame, j, &st);
        if (j < KEPT_JOINTS) kept[j] = st;
        sw_joint_world *w = &out[j];
        for (int k = 0; k < 3; k++) w->position[k] = (float)st.position[k];
        matrix_to_quat(&st.rotation, w->rotation);
        if (joint->has_end_site) {
            double e[3];
            m3_apply(&st.rotation, 0, joint->end_site, e);
            for (int k = 0; k < 3; k++) w->end_site[k] = (float)(st.position[k] + e[k]);
        } else {
            memcpy(w->end_site, w->position, sizeof w->end_site);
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
