/*
 * Channel preparation: Euler angles in double for all six orders (and back), unwrapping and
 * branch alignment of angle channels (the shared rule, angle.h), and the removal of the
 * heading and of the root's travel from one gait cycle. See docs/cycles.md.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/motion.h"
#include "angle.h"
#include "io/error_internal.h"
#include "io/finite.h"
#include "motion/fk_internal.h"
#include "motion/mat3.h"
#include "motion/root_layout.h"

#define PI 3.14159265358979323846
#define RAD (PI / 180.0)
#define DEG (180.0 / PI)

void sw_euler_to_rotation(const double xyz_deg[3], sw_rotation_order order, double out_m[3][3]) {
    if ((unsigned)order >= SW_ORDER_COUNT_) order = SW_ORDER_ZXY;
    int ax[3];
    sw_rotation_order_axes(order, ax);
    m3 a = m3_axis(ax[0], xyz_deg[ax[0]] * RAD), b = m3_axis(ax[1], xyz_deg[ax[1]] * RAD),
       c = m3_axis(ax[2], xyz_deg[ax[2]] * RAD);
    m3 ab = m3_mul(&a, &b), r = m3_mul(&ab, &c);
    memcpy(out_m, r.a, sizeof r.a);
}

void sw_rotation_to_euler(const double m[3][3], sw_rotation_order order, const double *near_xyz_deg,
                          double out_xyz_deg[3]) {
    if ((unsigned)order >= SW_ORDER_COUNT_) order = SW_ORDER_ZXY;
    int axes[3];
    sw_rotation_order_axes(order, axes);
    const int i = axes[0], j = axes[1], k = axes[2];
    /* R = Ri(a) Rj(b) Rk(c). With e = +1 for the cyclic orders (XYZ, YZX, ZXY), -1 otherwise:
     * R[i][k] = e sin b, R[i][i] = cos b cos c, R[i][j] = -e cos b sin c. */
    const double e = (j == (i + 1) % 3) ? 1.0 : -1.0;
    double cb = sqrt(m[i][i] * m[i][i] + m[i][j] * m[i][j]);
    double b = atan2(e * m[i][k], cb), a, c;
    /* c from its own entries unless truly locked (middle angle +-90 to rounding), where only
     * a +- c is defined: then c is kept at near's value (0 without near) */
    if (cb > 1e-12) c = atan2(-e * m[i][j], m[i][i]);
    else c = near_xyz_deg ? near_xyz_deg[k] * RAD : 0.0;
    /* a from M = R Rk(-c) Rj(-b) = Ri(a): solving it last absorbs the rounding of b and c, so
     * the angles give back the rotation to rounding also near the lock, where the textbook
     * formula for a divides two tiny numbers */
    {
        m3 r, uc = m3_axis(k, -c), ub = m3_axis(j, -b);
        memcpy(r.a, m, sizeof r.a);
        m3 t = m3_mul(&r, &uc), mm = m3_mul(&t, &ub);
        int p1 = (i + 1) % 3, p2 = (i + 2) % 3;
        a = atan2(mm.a[p2][p1], mm.a[p1][p1]);
    }
    double sol[2][3];
    sol[0][i] = a * DEG;
    sol[0][j] = b * DEG;
    sol[0][k] = c * DEG;
    /* the other angle set of the same rotation: (a + 180, 180 - b, c + 180) */
    sol[1][i] = a * DEG + 180.0;
    sol[1][j] = 180.0 - b * DEG;
    sol[1][k] = c * DEG + 180.0;
    if (!near_xyz_deg) {
        memcpy(out_xyz_deg, sol[0], sizeof sol[0]);
        return;
    }
    double best = INFINITY;
    for (int s = 0; s < 2; s++) {
        double cand[3], d = 0.0;
        for (int q = 0; q < 3; q++) {
            cand[q] = sw__angle_near(sol[s][q], near_xyz_deg[q]);
            d += (cand[q] - near_xyz_deg[q]) * (cand[q] - near_xyz_deg[q]);
        }
        if (d < best) {
            best = d;
            memcpy(out_xyz_deg, cand, sizeof cand);
        }
    }
}

void sw_angles_unwrap(double *values, int count, int stride) {
    if (!values || count < 2 || stride < 1) return;
    sw__angles_unwrap(values, count, (size_t)stride);
}

static int is_rotation(sw_channel_type t) { return t >= SW_CHANNEL_XROTATION && t <= SW_CHANNEL_ZROTATION; }

/* ------------------------------------------------------------------------------------------
 * sw_cycle_prepare
 * ---------------------------------------------------------------------------------------- */


int sw__root_layout_of(const sw_joint *root, sw__root_layout *out) {
    sw__root_layout L = {{-1, -1, -1}, {-1, -1, -1}, SW_ORDER_ZXY};
    for (int c = 0; c < root->channel_count; c++) {
        int t = (int)root->channels[c];
        int *slot = t <= SW_CHANNEL_ZPOSITION ? &L.pos[t] : &L.rot[t - SW_CHANNEL_XROTATION];
        *slot = *slot < 0 ? root->first_channel + c : -2; /* -2: repeated */
    }
    if (L.pos[0] < 0 || L.pos[1] < 0 || L.pos[2] < 0 || !sw_joint_rotation_order(root, &L.order)) return 0;
    *out = L;
    return 1;
}

/* Checks the arguments, the root's channels (one position and one rotation of each axis) and
 * that every input value is finite. */
static sw_result check_input(const sw_skeleton *skeleton, const double *frames_in, int frame_count,
                             double frame_time, const double *frames_out, const sw_cycle_travel *out_travel,
                             const char *clip, sw__root_layout *root_out, sw_error *err) {
    if (!frames_in || !frames_out || !out_travel || !sw_skeleton_valid(skeleton) || frame_count < 2 ||
        frame_count > SW_BVH_MAX_FRAMES || !(frame_time > 0.0) || !isfinite(frame_time)) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, clip, 0, 0,
                      "preparing a cycle needs a valid skeleton, input and output frames, at least 2 "
                      "frames and a positive frame time");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    const sw_joint *root = &skeleton->joints[0];
    if (!sw__root_layout_of(root, root_out)) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, clip, 0, 0,
                      "root joint '%s' needs one position and one rotation channel of each axis", root->name);
        return SW_ERROR_INVALID_ARGUMENT;
    }
    size_t nc = (size_t)skeleton->channel_count, n = (size_t)frame_count;
    if (nc == 0 || n > SW_BVH_MAX_VALUES / nc) return SW_ERROR_INVALID_ARGUMENT;
    long at = sw__first_non_finite(frames_in, n * nc);
    if (at >= 0) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, clip, 0, 0, "frame %ld channel %ld is not a finite number",
                      at / (long)nc, at % (long)nc);
        return SW_ERROR_INVALID_ARGUMENT;
    }
    return SW_OK;
}

/* Step 1 (from the input, before anything is written: frames_out may alias it): the walking
 * direction, the root's net horizontal travel, or on a treadmill the opposite of the right
 * stance foot's travel on the belt; fills heading (radians about +Y from +Z to +X), the
 * ground speed and the treadmill flag of *travel. */
static double measure_heading(const sw_skeleton *skeleton, const double *frames, int frame_count, double frame_time,
                              const sw__root_layout *L, int right_foot, sw_cycle_travel *travel) {
    size_t nc = (size_t)skeleton->channel_count, n = (size_t)frame_count;
    const double *first = frames, *last = frames + (n - 1) * nc;
    double duration = (double)(frame_count - 1) * frame_time;
    double root_v[2] = {(last[L->pos[0]] - first[L->pos[0]]) / duration, (last[L->pos[2]] - first[L->pos[2]]) / duration};
    double foot_v[2] = {0.0, 0.0};
    if (right_foot > 0) {
        /* the right foot is flat on the ground 12-30 % into a cycle that starts at its contact:
         * at rest overground, riding the belt backward on a treadmill */
        int fa = (int)lround(0.12 * (frame_count - 1)), fb = (int)lround(0.30 * (frame_count - 1));
        if (fb > fa) {
            sw__fk_state pa, pb; /* in double, by the one forward kinematics (fk.c) */
            sw__fk_joint(skeleton, frames + (size_t)fa * nc, right_foot, &pa);
            sw__fk_joint(skeleton, frames + (size_t)fb * nc, right_foot, &pb);
            double dt = (fb - fa) * frame_time;
            foot_v[0] = (pb.position[0] - pa.position[0]) / dt;
            foot_v[1] = (pb.position[2] - pa.position[2]) / dt;
        }
    }
    double root_speed = hypot(root_v[0], root_v[1]), foot_speed = hypot(foot_v[0], foot_v[1]);
    int treadmill = foot_speed > root_speed;
    double hx = treadmill ? -foot_v[0] : root_v[0], hz = treadmill ? -foot_v[1] : root_v[1];
    double heading = (hx == 0.0 && hz == 0.0) ? 0.0 : atan2(hx, hz); /* about +Y from +Z to +X */
    /* ground speed along the heading: the walk's own speed however the capture was made */
    travel->ground_speed = (root_v[0] - foot_v[0]) * sin(heading) + (root_v[1] - foot_v[1]) * cos(heading);
    travel->treadmill = treadmill;
    return heading;
}

/* Turns every frame by -heading about +Y: the root's x and z, and its orientation
 * pre-multiplied by the inverse yaw and decomposed again in its own order. */
static void unturn(double *frames, size_t n, size_t nc, const sw__root_layout *L, double heading) {
    double ch = cos(heading), sh = sin(heading);
    /* x' = cos(h) x - sin(h) z, z' = sin(h) x + cos(h) z */
    m3 unturn_m = m3_axis(1, -heading);
    double prev[3];
    for (size_t f = 0; f < n; f++) {
        double *v = frames + f * nc;
        double x = v[L->pos[0]], z = v[L->pos[2]];
        v[L->pos[0]] = ch * x - sh * z;
        v[L->pos[2]] = sh * x + ch * z;
        double ang[3] = {v[L->rot[0]], v[L->rot[1]], v[L->rot[2]]}, r[3][3], out[3];
        sw_euler_to_rotation(ang, L->order, r);
        m3 rm;
        memcpy(rm.a, r, sizeof r);
        m3 turned = m3_mul(&unturn_m, &rm);
        /* the nearest angle set to the previous frame's keeps the root continuous; the first
         * frame stays nearest its own input */
        sw_rotation_to_euler((const double(*)[3])turned.a, L->order, f ? prev : ang, out);
        for (int k = 0; k < 3; k++) v[L->rot[k]] = prev[k] = out[k];
    }
}

/* Step 2: subtracts the mean velocity times time, then the mean position, from the root's x
 * and z; records both in *travel. */
static void remove_travel(double *frames, size_t n, size_t nc, const sw__root_layout *L, double frame_time,
                          double duration, sw_cycle_travel *travel) {
    double vel[2], off[2] = {0.0, 0.0};
    const double *o0 = frames, *o1 = frames + (n - 1) * nc;
    vel[0] = (o1[L->pos[0]] - o0[L->pos[0]]) / duration;
    vel[1] = (o1[L->pos[2]] - o0[L->pos[2]]) / duration;
    for (size_t f = 0; f < n; f++) {
        double t = (double)f * frame_time;
        frames[f * nc + (size_t)L->pos[0]] -= vel[0] * t;
        frames[f * nc + (size_t)L->pos[2]] -= vel[1] * t;
        off[0] += frames[f * nc + (size_t)L->pos[0]];
        off[1] += frames[f * nc + (size_t)L->pos[2]];
    }
    off[0] /= (double)n;
    off[1] /= (double)n;
    for (size_t f = 0; f < n; f++) {
        frames[f * nc + (size_t)L->pos[0]] -= off[0];
        frames[f * nc + (size_t)L->pos[2]] -= off[1];
    }
    travel->velocity[0] = vel[0];
    travel->velocity[2] = vel[1];
    travel->offset[0] = off[0];
    travel->offset[2] = off[1];
}

sw_result sw_cycle_prepare(const sw_skeleton *skeleton, const double *frames_in, int frame_count,
                           double frame_time, const double *reference,
                           const sw_cycle_options *options, double *frames_out,
                           sw_cycle_travel *out_travel, sw_error *err) {
    static const sw_cycle_options defaults;
    const sw_cycle_options *o = options ? options : &defaults;
    const char *clip = o->name ? o->name : "<bvh>";
    sw__error_clear(err);
    if (out_travel) memset(out_travel, 0, sizeof *out_travel);
    sw__root_layout L;
    sw_result r = check_input(skeleton, frames_in, frame_count, frame_time, frames_out, out_travel, clip, &L, err);
    if (r != SW_OK) return r;
    size_t nc = (size_t)skeleton->channel_count, n = (size_t)frame_count;
    int rf = o->right_foot ? sw_skeleton_find_joint(skeleton, o->right_foot) : sw_skeleton_find_foot(skeleton, 1);
    double duration = (double)(frame_count - 1) * frame_time;
    double heading = measure_heading(skeleton, frames_in, frame_count, frame_time, &L, rf, out_travel);
    if (frames_out != frames_in) memmove(frames_out, frames_in, n * nc * sizeof *frames_out);
    unturn(frames_out, n, nc, &L, heading);
    remove_travel(frames_out, n, nc, &L, frame_time, duration, out_travel);

    /* 3. Every rotation channel continuous and on the reference's branch. */
    for (int j = 0; j < skeleton->joint_count; j++) {
        const sw_joint *jt = &skeleton->joints[j];
        for (int c = 0; c < jt->channel_count; c++) {
            if (!is_rotation(jt->channels[c])) continue;
            size_t ch_i = (size_t)(jt->first_channel + c);
            sw__angles_to_branch(frames_out + ch_i, frame_count, nc, reference ? reference[ch_i] : 0.0);
        }
    }
    out_travel->heading_deg = heading * DEG;
    out_travel->duration_s = duration;
    return SW_OK;
}
