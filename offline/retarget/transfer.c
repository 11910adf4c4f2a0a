/* A pose moved from one skeleton to another through the roles' anatomical frames
 * (docs/retarget.md, "Moving a pose"): the source's forward kinematics gives each role's frame
 * in the world; the target's role joints take the same frames, the spine spread over the
 * target's chain, roles the source lacks kept at their rest relation to their parent; then
 * the target's local rotations, top down, in its own Euler orders. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/motion.h"
#include "motion/fk_internal.h"
#include "motion/root_layout.h"
#include "retarget/retarget_internal.h"

void sw__transfer_free(sw__transfer *t) {
    if (!t) return;
    free(t->from_state);
    free(t->to_world);
    free(t->to_frame);
    memset(t, 0, sizeof *t);
}

sw_result sw__transfer_make(const sw__anatomy *from, const sw__anatomy *to, sw__transfer *out) {
    memset(out, 0, sizeof *out);
    out->from = from;
    out->to = to;
    out->scale = from->leg_length > 0 ? to->leg_length / from->leg_length : 1.0;
    out->from_state = malloc((size_t)from->skeleton->joint_count * sizeof *out->from_state);
    out->to_world = malloc((size_t)to->skeleton->joint_count * sizeof *out->to_world);
    out->to_frame = malloc(SW__SLOT_COUNT * sizeof *out->to_frame);
    if (!out->from_state || !out->to_world || !out->to_frame) {
        sw__transfer_free(out);
        return SW_ERROR_OUT_OF_MEMORY;
    }
    return SW_OK;
}

/* The rotation a fraction w of the way from a to b (quaternion slerp, the short way). */
static m3 slerp(const m3 *a, const m3 *b, double w) {
    double qa[4], qb[4], q[4];
    m3_to_quat(a, qa);
    m3_to_quat(b, qb);
    double d = qa[0] * qb[0] + qa[1] * qb[1] + qa[2] * qb[2] + qa[3] * qb[3];
    if (d < 0) {
        for (int k = 0; k < 4; k++) qb[k] = -qb[k];
        d = -d;
    }
    double ka = 1 - w, kb = w;
    if (d < 0.9999) {
        double theta = acos(d), s = sin(theta);
        ka = sin((1 - w) * theta) / s;
        kb = sin(w * theta) / s;
    }
    for (int k = 0; k < 4; k++) q[k] = ka * qa[k] + kb * qb[k];
    return m3_from_quat(q);
}

/* The source's frame of a slot in the pose, world: its joint's rotation times the frame in the
 * joint's axes. */
static m3 from_frame(const sw__transfer *t, int slot) {
    return m3_mul(&t->from_state[t->from->slot_joint[slot]].rotation, &t->from->in_joint[slot]);
}

/* A target spine joint's frame: the source's chain (pelvis at 0, its spine joints, the chest at
 * 1) sampled at the joint's place on the target's chain. */
static m3 spine_frame(const sw__transfer *t, int i) {
    const sw__anatomy *f = t->from;
    double u = t->to->spine_u[i], u0 = 0, u1 = 1;
    int s0 = SW_ROLE_PELVIS, s1 = SW_ROLE_CHEST;
    for (int k = 0; k < f->roles.spine_count; k++) {
        double uk = f->spine_u[k];
        if (uk <= u && uk >= u0) u0 = uk, s0 = SW_ROLE_COUNT + k;
        if (uk >= u && uk <= u1) u1 = uk, s1 = SW_ROLE_COUNT + k;
    }
    m3 a = from_frame(t, s0), b = from_frame(t, s1);
    return u1 > u0 ? slerp(&a, &b, (u - u0) / (u1 - u0)) : a;
}

/* The target slot's frame in this pose. parent: the nearest ancestor slot's, already made. */
static m3 target_frame(const sw__transfer *t, int slot, int parent) {
    const sw__anatomy *f = t->from, *g = t->to;
    if (slot < SW_ROLE_COUNT && f->slot_joint[slot] >= 0) return from_frame(t, slot);
    if (slot >= SW_ROLE_COUNT && f->slot_joint[SW_ROLE_CHEST] >= 0 && g->slot_joint[SW_ROLE_CHEST] >= 0)
        return spine_frame(t, slot - SW_ROLE_COUNT);
    /* a role the source lacks: its rest relation to its parent slot */
    m3 rel = m3_tmul(&g->rest_frame[parent], &g->rest_frame[slot]);
    return m3_mul(&t->to_frame[parent], &rel);
}

static int is_rotation(sw_channel_type c) { return c >= SW_CHANNEL_XROTATION && c <= SW_CHANNEL_ZROTATION; }

void sw__transfer_pose(const sw__transfer *t, const double *from_pose, const double *near, double *out) {
    const sw__anatomy *f = t->from, *g = t->to;
    const sw_skeleton *fs = f->skeleton, *gs = g->skeleton;
    sw__fk_state *fw = t->from_state;
    for (int j = 0; j < fs->joint_count; j++) {
        int p = fs->joints[j].parent;
        sw__fk_place(&fs->joints[j], from_pose, p >= 0 ? &fw[p] : NULL, &fw[j]);
    }
    if (!near) near = g->rest_values;
    sw__root_layout from_root, to_root;
    int from_has_root = sw__root_layout_of(&fs->joints[0], &from_root);
    int to_has_root = sw__root_layout_of(&gs->joints[0], &to_root);
    for (int j = 0; j < gs->joint_count; j++) {
        const sw_joint *joint = &gs->joints[j];
        int p = joint->parent, slot = g->slot_of[j];
        for (int c = 0; c < joint->channel_count; c++)
            out[joint->first_channel + c] = g->rest_values[joint->first_channel + c];
        if (slot < 0) {
            t->to_world[j] = p >= 0 ? m3_mul(&t->to_world[p], &g->rest.local[j]) : g->rest.local[j];
            continue;
        }
        int parent_slot = -1;
        for (int a = p; a >= 0 && parent_slot < 0; a = gs->joints[a].parent) parent_slot = g->slot_of[a];
        t->to_frame[slot] = target_frame(t, slot, parent_slot);
        m3 in_t;
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 3; c++) in_t.a[r][c] = g->in_joint[slot].a[c][r];
        t->to_world[j] = m3_mul(&t->to_frame[slot], &in_t);
        m3 local = p >= 0 ? m3_tmul(&t->to_world[p], &t->to_world[j]) : t->to_world[j];
        /* the joint's Euler angles in its own order, nearest to near's */
        sw_rotation_order order;
        sw_joint_rotation_order(joint, &order);
        double near_xyz[3] = {0, 0, 0}, xyz[3];
        for (int c = 0; c < joint->channel_count; c++)
            if (is_rotation(joint->channels[c]))
                near_xyz[joint->channels[c] - SW_CHANNEL_XROTATION] = near[joint->first_channel + c];
        sw_rotation_to_euler((const double(*)[3])local.a, order, near_xyz, xyz);
        for (int c = 0; c < joint->channel_count; c++)
            if (is_rotation(joint->channels[c])) out[joint->first_channel + c] = xyz[joint->channels[c] - SW_CHANNEL_XROTATION];
    }
    /* the root's translation: the source's, on the target's scale */
    if (from_has_root && to_has_root)
        for (int k = 0; k < 3; k++) out[to_root.pos[k]] = from_pose[from_root.pos[k]] * t->scale;
}
