/* Edits of a whole clip that keep what it shows: the up axis changed, the rotation order
 * changed, the units scaled, frames cut. Each checks the whole skeleton before it writes. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/convert.h"
#include "slopewalk/offline/motion.h"
#include "io/error_internal.h"

/* Where a joint's channels stand in its list: pos[axis] and rot[axis], -1 when absent;
 * rot_slot[k]: the list position of its k-th rotation channel. */
typedef struct joint_slots {
    int pos[3], rot[3], rot_slot[3];
    int pos_count, rot_count;
} joint_slots;

/* 0 when a channel type repeats or a joint has more than three rotation channels. */
static int slots_of(const sw_joint *j, joint_slots *s) {
    for (int k = 0; k < 3; k++) s->pos[k] = s->rot[k] = s->rot_slot[k] = -1;
    s->pos_count = s->rot_count = 0;
    for (int c = 0; c < j->channel_count; c++) {
        int t = (int)j->channels[c];
        if (t <= SW_CHANNEL_ZPOSITION) {
            if (s->pos[t] >= 0) return 0;
            s->pos[t] = c;
            s->pos_count++;
        } else {
            int axis = t - SW_CHANNEL_XROTATION;
            if (s->rot[axis] >= 0 || s->rot_count == 3) return 0;
            s->rot[axis] = c;
            s->rot_slot[s->rot_count++] = c;
        }
    }
    return 1;
}

/* The joint's rotation order, for a joint with one rotation channel of each axis. */
static sw_rotation_order order_of(const sw_joint *j) {
    sw_rotation_order order = SW_ORDER_XYZ;
    sw_joint_rotation_order(j, &order);
    return order;
}

/* Every joint has no or one rotation channel of each axis (and, with positions_whole, no or
 * all three position channels). */
static sw_result check_joints(const sw_bvh *bvh, int positions_whole, const char *what, sw_error *err) {
    if (!bvh || !sw_skeleton_valid(&bvh->skeleton) || bvh->frame_count < 0 || (bvh->frame_count > 0 && !bvh->values)) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, "<bvh>", 0, 0, "%s: not a valid clip", what);
        return SW_ERROR_INVALID_ARGUMENT;
    }
    for (int i = 0; i < bvh->skeleton.joint_count; i++) {
        const sw_joint *j = &bvh->skeleton.joints[i];
        joint_slots s;
        if (!slots_of(j, &s) || (s.rot_count != 0 && s.rot_count != 3) ||
            (positions_whole && s.pos_count != 0 && s.pos_count != 3)) {
            sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, "<bvh>", 0, 0,
                          "%s: joint '%s' needs no or one rotation channel of each axis%s", what, j->name,
                          positions_whole ? " and no or all three position channels" : "");
            return SW_ERROR_INVALID_ARGUMENT;
        }
    }
    return SW_OK;
}

static void mat_apply(const double a[3][3], const double v[3], double out[3]) {
    for (int r = 0; r < 3; r++) out[r] = a[r][0] * v[0] + a[r][1] * v[1] + a[r][2] * v[2];
}

/* out = a m b, 3x3 row-major. */
static void mat_sandwich(const double a[3][3], const double m[3][3], const double b[3][3], double out[3][3]) {
    double am[3][3];
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++) am[r][c] = a[r][0] * m[0][c] + a[r][1] * m[1][c] + a[r][2] * m[2][c];
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++) out[r][c] = am[r][0] * b[0][c] + am[r][1] * b[1][c] + am[r][2] * b[2][c];
}

/* Replaces a joint's rotation in every frame by what `make` makes of it, decomposed in
 * `to_order` into the slots `to` (rot[axis] list positions), continuous from frame to frame.
 * make(m, user, out): the new rotation matrix from the old one. */
typedef void (*rotation_map)(const double m[3][3], const void *user, double out[3][3]);

static void remap_rotations(sw_bvh *bvh, const sw_joint *j, const joint_slots *from, sw_rotation_order from_order,
                            const int to_rot[3], sw_rotation_order to_order, rotation_map make, const void *user) {
    size_t stride = (size_t)bvh->skeleton.channel_count;
    double previous[3] = {0, 0, 0};
    for (int f = 0; f < bvh->frame_count; f++) {
        double *row = bvh->values + (size_t)f * stride + j->first_channel;
        double xyz[3], m[3][3], turned[3][3], out[3];
        for (int k = 0; k < 3; k++) xyz[k] = row[from->rot[k]];
        sw_euler_to_rotation(xyz, from_order, m);
        make((const double(*)[3])m, user, turned);
        /* the first frame near its own old angles, every later one near the frame before */
        sw_rotation_to_euler((const double(*)[3])turned, to_order, f == 0 ? xyz : previous, out);
        for (int k = 0; k < 3; k++) row[to_rot[k]] = previous[k] = out[k];
    }
}

/* --- the up axis ---------------------------------------------------------------------- */

/* The rotation taking the `from` up axis to `to`: Z up -> Y up is (x, y, z) -> (x, z, -y). */
static void up_turn(sw_up_axis from, double a[3][3]) {
    static const double z_to_y[3][3] = {{1, 0, 0}, {0, 0, 1}, {0, -1, 0}};
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++) a[r][c] = from == SW_UP_Z ? z_to_y[r][c] : z_to_y[c][r];
}

typedef struct conjugation {
    double a[3][3], at[3][3];
} conjugation;

static void conjugate(const double m[3][3], const void *user, double out[3][3]) {
    const conjugation *c = user;
    mat_sandwich(c->a, m, c->at, out);
}

static void turn_vector(const double a[3][3], double v[3]) {
    double t[3];
    mat_apply(a, v, t);
    memcpy(v, t, sizeof t);
}

sw_result sw_bvh_change_up(sw_bvh *bvh, sw_up_axis from, sw_up_axis to, sw_error *err) {
    sw__error_clear(err);
    if ((from != SW_UP_Y && from != SW_UP_Z) || (to != SW_UP_Y && to != SW_UP_Z)) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, "<bvh>", 0, 0, "changing the up axis: y or z, each way");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    sw_result r = check_joints(bvh, 1, "changing the up axis", err);
    if (r != SW_OK || from == to) return r;
    conjugation c;
    up_turn(from, c.a);
    for (int i = 0; i < 3; i++)
        for (int k = 0; k < 3; k++) c.at[i][k] = c.a[k][i];
    size_t stride = (size_t)bvh->skeleton.channel_count;
    for (int i = 0; i < bvh->skeleton.joint_count; i++) {
        sw_joint *j = &bvh->skeleton.joints[i];
        joint_slots s;
        slots_of(j, &s);
        turn_vector((const double(*)[3])c.a, j->offset);
        if (j->has_end_site) turn_vector((const double(*)[3])c.a, j->end_site);
        if (s.pos_count == 3)
            for (int f = 0; f < bvh->frame_count; f++) {
                double *row = bvh->values + (size_t)f * stride + j->first_channel, t[3];
                for (int k = 0; k < 3; k++) t[k] = row[s.pos[k]];
                turn_vector((const double(*)[3])c.a, t);
                for (int k = 0; k < 3; k++) row[s.pos[k]] = t[k];
            }
        if (s.rot_count == 3) remap_rotations(bvh, j, &s, order_of(j), s.rot, order_of(j), conjugate, &c);
    }
    return SW_OK;
}

/* --- the rotation order ----------------------------------------------------------------- */

static void same_rotation(const double m[3][3], const void *user, double out[3][3]) {
    (void)user;
    memcpy(out, m, sizeof(double[3][3]));
}

sw_result sw_bvh_set_rotation_order(sw_bvh *bvh, sw_rotation_order order, sw_error *err) {
    sw__error_clear(err);
    int axes[3];
    if (sw_rotation_order_axes(order, axes) != SW_OK) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, "<bvh>", 0, 0, "changing the rotation order: no such order");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    sw_result r = check_joints(bvh, 0, "changing the rotation order", err);
    if (r != SW_OK) return r;
    for (int i = 0; i < bvh->skeleton.joint_count; i++) {
        sw_joint *j = &bvh->skeleton.joints[i];
        joint_slots s;
        slots_of(j, &s);
        if (s.rot_count != 3) continue;
        sw_rotation_order old = order_of(j);
        int to_rot[3];
        for (int k = 0; k < 3; k++) {
            to_rot[axes[k]] = s.rot_slot[k];
            j->channels[s.rot_slot[k]] = (sw_channel_type)(SW_CHANNEL_XROTATION + axes[k]);
        }
        remap_rotations(bvh, j, &s, old, to_rot, order, same_rotation, NULL);
    }
    return SW_OK;
}

/* --- units and frames ------------------------------------------------------------------- */

sw_result sw_bvh_scale(sw_bvh *bvh, double factor, sw_error *err) {
    sw__error_clear(err);
    if (!(isfinite(factor) && factor > 0.0)) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, "<bvh>", 0, 0, "the scale must be a finite number > 0");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    sw_result r = check_joints(bvh, 0, "scaling", err);
    if (r != SW_OK) return r;
    size_t stride = (size_t)bvh->skeleton.channel_count;
    for (int i = 0; i < bvh->skeleton.joint_count; i++) {
        sw_joint *j = &bvh->skeleton.joints[i];
        for (int k = 0; k < 3; k++) {
            j->offset[k] *= factor;
            j->end_site[k] *= factor;
        }
        for (int c = 0; c < j->channel_count; c++) {
            if (j->channels[c] > SW_CHANNEL_ZPOSITION) continue;
            for (int f = 0; f < bvh->frame_count; f++) bvh->values[(size_t)f * stride + (size_t)(j->first_channel + c)] *= factor;
        }
    }
    return SW_OK;
}

sw_result sw_bvh_cut(sw_bvh *bvh, int first, int count, sw_error *err) {
    sw__error_clear(err);
    if (!bvh || bvh->frame_count < 0 || first < 0 || count < 0 || first > bvh->frame_count - count) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, "<bvh>", 0, 0, "frames %d to %d are not within the clip's %d", first,
                      first + count - 1, bvh ? bvh->frame_count : 0);
        return SW_ERROR_INVALID_ARGUMENT;
    }
    size_t stride = (size_t)bvh->skeleton.channel_count;
    if (count > 0 && first > 0)
        memmove(bvh->values, bvh->values + (size_t)first * stride, (size_t)count * stride * sizeof *bvh->values);
    bvh->frame_count = count;
    return SW_OK;
}
