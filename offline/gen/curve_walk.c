/*
 * A walk of the standard character from the sagittal angles of its legs (curve_walk.h;
 * docs/generator.md, "Walks from sagittal curves").
 *
 * Per frame: the legs' hip, knee and ankle X channels are the curves (the left leg half a
 * cycle behind the right); the pelvis, trunk, head and arms follow the body style as
 * functions of the phase; each hip's frontal angle is solved so that the ankle stays on its
 * track beside the midline; the toes bend up to stay flat on the ground while the heel rises.
 * Then, over the whole clip, the root: its height along the surface normal puts the lowest
 * sole point of either foot on the slope's surface, and its travel along the surface is the
 * opposite of the travel of the foot that is on the ground (a soft minimum over the feet's
 * lowest points), so the supporting foot neither slides nor sinks; on a treadmill the same
 * walk is seen from the belt's frame.
 *
 * Angles in degrees in the channels, radians inside; cm; world Y up, walking toward +Z, X to
 * the character's left; the surface is the plane y = z tan(slope).
 */
#include "gen/curve_walk.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gen/gen_internal.h"
#include "motion/mat3.h"

#define PI 3.14159265358979323846
#define RAD (PI / 180.0)
#define DEG (180.0 / PI)
#define CH(j) (3 + 3 * (j)) /* first (Z) channel of joint j >= 1; the root's Z is channel 3 */

void sw__body_style_neutral(sw__body_style *s) {
    memset(s, 0, sizeof *s);
    s->tilt_rock_deg = 1.0;
    s->list_deg = 1.5;
    s->yaw_deg = 4.0;
    s->sway_cm = 2.0;
    s->trunk_deg = 3.0;
    s->arm_swing_deg = 15.0;
    s->arm_abd_deg = 8.0;
    s->elbow_deg = 15.0;
    s->elbow_swing_deg = 8.0;
    s->hand_deg = -5.0;
    s->foot_x_cm = 7.0;
    s->toe_out_deg[0] = s->toe_out_deg[1] = 6.0;
}

void sw__periodic_from_closed(const double *x, int n, double *out) {
    double gap = x[n - 1] - x[0];
    for (int k = 0; k < n - 1; k++) out[k] = x[k] - gap * k / (n - 1);
}

double sw__periodic_curve_at(const double *s, int n, double phase) {
    double x = (phase - floor(phase)) * n;
    int i = (int)floor(x);
    double u = x - i;
    if (i >= n) { /* phase just below an integer rounded up */
        i = 0;
        u = 0.0;
    }
    double p0 = s[(i + n - 1) % n], p1 = s[i], p2 = s[(i + 1) % n], p3 = s[(i + 2) % n];
    return p1 + 0.5 * u * ((p2 - p0) + u * ((2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) + u * (3.0 * (p1 - p2) + p3 - p0)));
}

static m3 m3_zxy_deg(const double zxy[3]) {
    m3 a = m3_axis(2, zxy[0] * RAD), b = m3_axis(0, zxy[1] * RAD), c = m3_axis(1, zxy[2] * RAD);
    m3 ab = m3_mul(&a, &b);
    return m3_mul(&ab, &c);
}

static double smoothstep(double x, double lo, double hi) {
    double s = (x - lo) / (hi - lo);
    s = s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s);
    return s * s * (3.0 - 2.0 * s);
}

/* The toes stay bent up this much (degrees) through early swing, as after a real push-off
 * (the toe joint's extension there is 30-40 degrees in real walking), straightening before the
 * heel strike; it lifts the toe tip about 3 cm where the foot passes closest to the ground. */
#define SWING_TOE_DEG 30.0

/* ---- one leg's forward kinematics, relative to the root's position ----------------------- */

enum { HEEL = 0, BALL, TIP, SOLE_POINTS };

/* The channels of one leg (degrees, Z X Y per joint). */
typedef struct leg {
    double upleg[3], knee[3], foot[3], toe[3];
} leg;

typedef struct leg_frames {
    m3 foot;          /* the foot's world orientation */
    double toe[3];    /* the toe joint */
} leg_frames;

static void add3(double *a, const double *b) {
    for (int i = 0; i < 3; i++) a[i] += b[i];
}

/* Sole points (heel, ball, toe tip) of one leg relative to the root, and the foot's frames. */
static void leg_points(const m3 *pelvis, int side, const leg *l, double out[SOLE_POINTS][3], leg_frames *fr) {
    double hip[3] = {(side ? -1.0 : 1.0) * SW__GEN_HIP_HALF_WIDTH, -SW__GEN_HIP_DROP, 0.0}, p[3], v[3];
    m3_apply(pelvis, 0, hip, p);
    m3 r = m3_zxy_deg(l->upleg), thigh = m3_mul(pelvis, &r);
    double knee_off[3] = {0.0, -SW__GEN_THIGH, 0.0}, ankle_off[3] = {0.0, -SW__GEN_SHIN, 0.0};
    m3_apply(&thigh, 0, knee_off, v);
    add3(p, v);
    r = m3_zxy_deg(l->knee);
    m3 shin = m3_mul(&thigh, &r);
    m3_apply(&shin, 0, ankle_off, v);
    add3(p, v); /* the ankle */
    r = m3_zxy_deg(l->foot);
    fr->foot = m3_mul(&shin, &r);
    double heel[3] = SW__GEN_SOLE_HEEL_FOOT, toe_off[3] = {0.0, SW__GEN_TOE_UP - SW__GEN_ANKLE_HEIGHT, SW__GEN_TOE_FORWARD};
    m3_apply(&fr->foot, 0, heel, v);
    for (int i = 0; i < 3; i++) out[HEEL][i] = p[i] + v[i];
    m3_apply(&fr->foot, 0, toe_off, v);
    for (int i = 0; i < 3; i++) fr->toe[i] = p[i] + v[i];
    r = m3_zxy_deg(l->toe);
    m3 toe = m3_mul(&fr->foot, &r);
    double ball[3] = SW__GEN_SOLE_BALL_TOE, tip[3] = SW__GEN_SOLE_TIP_TOE;
    m3_apply(&toe, 0, ball, v);
    for (int i = 0; i < 3; i++) out[BALL][i] = fr->toe[i] + v[i];
    m3_apply(&toe, 0, tip, v);
    for (int i = 0; i < 3; i++) out[TIP][i] = fr->toe[i] + v[i];
}

/* The hip's frontal angle (Z, degrees) that puts the ankle at lateral position x_rel (relative
 * to the root) for the given sagittal angles: the flexed leg lies in the thigh's Y-Z plane, so
 * its ankle's X after the pelvis is A sin z + B cos z + const, solved exactly. */
static double hip_frontal(const m3 *pelvis, int side, double hip_x_deg, double knee_x_deg, double x_rel) {
    double k = knee_x_deg * RAD, h = hip_x_deg * RAD;
    /* the shank in the thigh frame, then the thigh's X rotation */
    double y0 = -SW__GEN_THIGH - SW__GEN_SHIN * cos(k), z0 = -SW__GEN_SHIN * sin(k);
    double vy = y0 * cos(h) - z0 * sin(h), vz = y0 * sin(h) + z0 * cos(h);
    double hip[3] = {(side ? -1.0 : 1.0) * SW__GEN_HIP_HALF_WIDTH, -SW__GEN_HIP_DROP, 0.0}, hp[3];
    m3_apply(pelvis, 0, hip, hp);
    double a = -pelvis->a[0][0] * vy, b = pelvis->a[0][1] * vy, c = x_rel - hp[0] - pelvis->a[0][2] * vz;
    double rr = sqrt(a * a + b * b), q = c / rr;
    q = q > 1.0 ? 1.0 : (q < -1.0 ? -1.0 : q);
    return (asin(q) - atan2(b, a)) * DEG;
}

/* ---- the walk ----------------------------------------------------------------------------- */

/* Right-leg phase (cycles) at time t from the contact times; k: a search hint, advanced. */
static double phase_at(const sw__curve_walk_desc *d, double t, int *k) {
    while (*k + 2 < d->contact_count && d->contact_s[*k + 1] <= t) (*k)++;
    double t0 = d->contact_s[*k], t1 = d->contact_s[*k + 1];
    return *k + (t - t0) / (t1 - t0);
}

/* The legs' channels from the sagittal angles at `phase`: hip flexion, knee flexion and ankle
 * dorsiflexion as X rotations, the hip's frontal angle that keeps each ankle on its track
 * (sway_x: the root's sideways offset), the sole level across, the toe-out. 0 for a
 * non-finite angle. */
static int legs_pose(const sw__curve_walk_desc *d, const m3 *pelvis, const double rot[3], double phase,
                     double sway_x, leg legs[2]) {
    const sw__body_style *st = d->style;
    memset(legs, 0, 2 * sizeof *legs);
    for (int side = 0; side < 2; side++) { /* 0 left, 1 right */
        double a[3];
        d->angles(d->user, side ? phase : phase - 0.5, a);
        if (!isfinite(a[0]) || !isfinite(a[1]) || !isfinite(a[2])) return 0;
        leg *l = &legs[side];
        l->upleg[1] = -a[0];
        l->knee[1] = a[1];
        l->foot[1] = -a[2];
        double track = (side ? -1.0 : 1.0) * st->foot_x_cm - sway_x;
        l->upleg[0] = hip_frontal(pelvis, side, l->upleg[1], l->knee[1], track);
        l->foot[0] = -(rot[0] + l->upleg[0]); /* the sole level across */
        l->foot[2] = (side ? -1.0 : 1.0) * st->toe_out_deg[side];
    }
    return 1;
}

/* The toes: flat on the ground while the heel rises, straight again as the ball lifts off,
 * bent up through early swing. Then the legs' channels into out and their sole points
 * (relative to the root) into sole. */
static void toes_pose(const sw__curve_walk_desc *d, const m3 *pelvis, double phase, leg legs[2], double *out,
                      double sole[2][SOLE_POINTS][3]) {
    const double slope = d->slope_deg * RAD, nrm[3] = {0.0, cos(slope), -sin(slope)};
    leg_frames fr[2];
    double low = 1e30;
    for (int side = 0; side < 2; side++) {
        leg_points(pelvis, side, &legs[side], sole[side], &fr[side]);
        for (int k = HEEL; k <= BALL; k++) {
            double h = nrm[0] * sole[side][k][0] + nrm[1] * sole[side][k][1] + nrm[2] * sole[side][k][2];
            if (h < low) low = h;
        }
    }
    for (int side = 0; side < 2; side++) {
        double along[3] = {0.0, 0.0, 1.0}, dir[3];
        m3_apply(&fr[side].foot, 0, along, dir);
        double pitch = asin(fmax(-1.0, fmin(1.0, nrm[0] * dir[0] + nrm[1] * dir[1] + nrm[2] * dir[2]))) * DEG;
        const double *b = sole[side][BALL];
        double ball = nrm[0] * b[0] + nrm[1] * b[1] + nrm[2] * b[2] - low;
        double on_ground = 1.0 - smoothstep(ball, 0.5, 3.0);
        double own = (side ? phase : phase - 0.5) - floor(side ? phase : phase - 0.5);
        double swing_up = -SWING_TOE_DEG * (1.0 - smoothstep(own, 0.75, 0.95)) * smoothstep(own, 0.45, 0.6);
        legs[side].toe[1] = on_ground * fmin(0.0, pitch) + (1.0 - on_ground) * swing_up;
        leg_points(pelvis, side, &legs[side], sole[side], &fr[side]);
        int up = side ? SW__J_RUPLEG : SW__J_LUPLEG, kn = side ? SW__J_RLEG : SW__J_LLEG;
        int ft = side ? SW__J_RFOOT : SW__J_LFOOT, to = side ? SW__J_RTOE : SW__J_LTOE;
        memcpy(out + CH(up), legs[side].upleg, sizeof legs[side].upleg);
        memcpy(out + CH(kn), legs[side].knee, sizeof legs[side].knee);
        memcpy(out + CH(ft), legs[side].foot, sizeof legs[side].foot);
        memcpy(out + CH(to), legs[side].toe, sizeof legs[side].toe);
    }
}

/* The trunk: lean (relative to the pelvis) split over spine and chest, the list mostly undone,
 * the thorax counter-rotating against the pelvis; neck and head keep the gaze level. rot: the
 * pelvis's list, tilt and yaw. */
static void trunk_pose(const sw__body_style *st, const double rot[3], double lean, double *out) {
    double list = rot[0], yaw = rot[2];
    out[CH(SW__J_SPINE) + 0] = -0.5 * list + st->spine_side_deg;
    out[CH(SW__J_SPINE) + 1] = 0.5 * lean;
    out[CH(SW__J_SPINE) + 2] = -0.4 * yaw;
    out[CH(SW__J_CHEST) + 0] = -0.3 * list;
    out[CH(SW__J_CHEST) + 1] = 0.5 * lean;
    out[CH(SW__J_CHEST) + 2] = -0.5 * yaw;
    double gaze = -(rot[1] + lean) + st->head_deg;
    out[CH(SW__J_NECK) + 0] = -0.1 * list;
    out[CH(SW__J_NECK) + 1] = 0.35 * gaze;
    out[CH(SW__J_NECK) + 2] = -0.05 * yaw;
    out[CH(SW__J_HEAD) + 0] = st->head_side_deg - st->spine_side_deg;
    out[CH(SW__J_HEAD) + 1] = 0.35 * gaze;
    out[CH(SW__J_HEAD) + 2] = -0.05 * yaw + st->head_turn_deg;
}

/* The arms swing against the legs with a small lag; the elbow bends more on the forward
 * swing. tilt: the pelvis's; lean: the trunk's relative to it. */
static void arms_pose(const sw__body_style *st, double phase, double tilt, double lean, double *out) {
    double ca = cos(2 * PI * phase - 2 * PI * 0.04);
    double hang = 0.5 * (tilt + lean); /* keeps the arms near vertical when the trunk leans */
    for (int side = 0; side < 2; side++) {
        double sgn = side ? 1.0 : -1.0; /* right arm back (+X) at right contact */
        double amp = st->arm_swing_deg * (side ? 1.0 + st->arm_lr : 1.0 - st->arm_lr);
        double swing = sgn * amp * ca;
        int sh = side ? SW__J_RSHOULDER : SW__J_LSHOULDER, ua = side ? SW__J_RARM : SW__J_LARM;
        int fa = side ? SW__J_RFOREARM : SW__J_LFOREARM, hd = side ? SW__J_RHAND : SW__J_LHAND;
        double out_sign = side ? -1.0 : 1.0; /* abduction is +Z on the left, -Z on the right */
        out[CH(sh) + 0] = out_sign * st->shrug_deg;
        out[CH(ua) + 0] = out_sign * st->arm_abd_deg;
        out[CH(ua) + 1] = st->arm_fwd_deg + hang + swing;
        double fwd = amp > 1e-9 ? 0.5 - 0.5 * fmax(-1.0, fmin(1.0, swing / amp)) : 0.5; /* 1 = forward */
        out[CH(fa) + 1] = -(st->elbow_deg + st->elbow_swing_deg * fwd);
        out[CH(fa) + 2] = out_sign * (10.0 + st->forearm_twist_deg);
        out[CH(hd) + 1] = st->hand_deg;
    }
}

/* Everything but the root's translation along and across the surface, for one frame; writes
 * the sole points relative to the root (6 x 3: left heel, ball, tip, right heel, ball, tip).
 * 0 for a non-finite leg angle. */
static int frame_pose(const sw__curve_walk_desc *d, double tilt, double phase, double *out,
                      double sole[2][SOLE_POINTS][3]) {
    const sw__body_style *st = d->style;
    double c1 = cos(2 * PI * phase), s1 = sin(2 * PI * phase);

    /* pelvis: sway toward the stance leg, yaw that brings the leading hip forward, list that
     * drops the swing side, tilt that rocks a little */
    double rot[3] = {-st->list_deg * s1, tilt + st->tilt_rock_deg * sin(4 * PI * phase + 0.6), st->yaw_deg * c1};
    m3 pelvis = m3_zxy_deg(rot);
    memset(out, 0, 66 * sizeof *out);
    out[0] = -st->sway_cm * s1;
    out[3] = rot[0];
    out[4] = rot[1];
    out[5] = rot[2];

    leg legs[2];
    if (!legs_pose(d, &pelvis, rot, phase, out[0], legs)) return 0;
    toes_pose(d, &pelvis, phase, legs, out, sole);
    double lean = st->trunk_deg - tilt + 0.8 * sin(4 * PI * phase + 1.2); /* relative to the pelvis */
    trunk_pose(st, rot, lean, out);
    arms_pose(st, phase, rot[1], lean, out);
    return 1;
}

/* The slope (degrees) of the line from the trailing foot's lowest sole point to the leading
 * heel at a heel strike, in the pelvis-level frame (before the root is placed): at phase 0
 * the right heel and the left foot, at phase 0.5 the left heel and the right foot; the mean of
 * the two. */
static double contact_line_slope(const sw__curve_walk_desc *d, double tilt) {
    double frame[66], sole[2][SOLE_POINTS][3], sum = 0.0;
    for (int lead = 1; lead >= 0; lead--) {
        frame_pose(d, tilt, lead ? 0.0 : 0.5, frame, sole);
        const double *heel = sole[lead][HEEL];
        /* the trailing foot's lowest point along the direction normal to the line is the one
         * the line rests on: the lowest in the slope's frame, found with the target slope */
        double s = d->slope_deg * RAD, best = 1e30;
        const double *trail = sole[1 - lead][0];
        for (int k = 0; k < SOLE_POINTS; k++) {
            const double *p = sole[1 - lead][k];
            double h = cos(s) * p[1] - sin(s) * p[2];
            if (h < best) {
                best = h;
                trail = p;
            }
        }
        sum += atan2(heel[1] - trail[1], heel[2] - trail[2]) * DEG;
    }
    return 0.5 * sum;
}

/* The pelvis tilt that puts both feet on the surface at each heel strike. The data give the
 * hip's flexion relative to the pelvis, not the pelvis itself, and a forward tilt turns both
 * legs back about the hips, tilting that contact line down by the same angle; two Newton steps
 * with that unit slope settle the small effect of the pelvis's list and yaw. */
static double solve_tilt(const sw__curve_walk_desc *d) {
    double tilt = 0.0;
    for (int it = 0; it < 3; it++) tilt += contact_line_slope(d, tilt) - d->slope_deg;
    return tilt;
}

/* How much a foot may carry the body at its own phase (cycles since its heel strike): 1 from
 * the heel strike through the other foot's heel strike at 0.5, fading out over the time toe-off
 * falls in (0.5 to 0.7 in level and ramp walking), 0 in swing. Without it a swing foot that
 * passes the ground within a few millimetres (real curves on another body's proportions) could
 * be taken for the foot on the ground. */
static double stance_weight(double phase) {
    double p = phase - floor(phase);
    return p < 0.5 ? 1.0 : 1.0 - smoothstep(p, 0.5, 0.7);
}

/* The root's travel along the surface at frame f (cm). */
static double travel_at(const double *values, const double dir[3], int f) {
    const double *v = values + (size_t)f * 66;
    return v[1] * dir[1] + v[2] * dir[2];
}

/* The root's travel at time t, interpolated between frames (clamped to the clip). */
static double travel_at_time(const sw__curve_walk_desc *d, const double *values, const double dir[3], double t) {
    double x = t * d->fps;
    if (x <= 0.0) return travel_at(values, dir, 0);
    if (x >= d->frame_count - 1) return travel_at(values, dir, d->frame_count - 1);
    int f = (int)floor(x);
    return travel_at(values, dir, f) + (x - f) * (travel_at(values, dir, f + 1) - travel_at(values, dir, f));
}

/* The walk seen from a treadmill's belt: the belt carries away, cycle by cycle, exactly what
 * the walker travels in that cycle (heel strike to heel strike, linear in between), so the
 * root surges within a stride but does not drift, and a foot on the ground rides the belt at
 * that cycle's speed. Before the first and after the last heel strike in the clip the nearest
 * cycle's speed goes on. */
static sw_result to_belt_frame(const sw__curve_walk_desc *d, double *values, const double dir[3]) {
    const double *t = d->contact_s;
    const int n = d->contact_count;
    double *at = malloc((size_t)n * sizeof *at); /* the travel at each heel strike, before any change */
    if (!at) return SW_ERROR_OUT_OF_MEMORY;
    /* inside the clip from the frames; the heel strikes before its start and after its end
     * (its first and last cycles run over the edges) at the speed of the neighbouring cycle */
    double end = (d->frame_count - 1) / d->fps;
    int lo = 0, hi = n - 1;
    while (lo < n && t[lo] < 0.0) lo++;
    while (hi >= 0 && t[hi] > end) hi--;
    for (int k = 0; k < n; k++) at[k] = travel_at_time(d, values, dir, t[k]);
    if (hi - lo >= 1) {
        for (int k = lo - 1; k >= 0; k--)
            at[k] = at[k + 1] - (at[k + 2] - at[k + 1]) * (t[k + 1] - t[k]) / (t[k + 2] - t[k + 1]);
        for (int k = hi + 1; k < n; k++)
            at[k] = at[k - 1] + (at[k - 1] - at[k - 2]) * (t[k] - t[k - 1]) / (t[k - 1] - t[k - 2]);
    }
    int k = 0;
    for (int f = 0; f < d->frame_count; f++) {
        double time = f / d->fps;
        while (k + 2 < n && t[k + 1] <= time) k++;
        double belt = at[k] + (at[k + 1] - at[k]) * (time - t[k]) / (t[k + 1] - t[k]);
        double *out = values + (size_t)f * 66;
        out[1] -= belt * dir[1];
        out[2] -= belt * dir[2];
    }
    free(at);
    return SW_OK;
}

/* The root along the surface (cm, from frame 0) and along its normal, from the sole points of
 * every frame: see the file comment. Each foot's pull on the root's travel is its stance weight
 * times a soft minimum over the feet's lowest points (scale 0.5 cm, about the height difference
 * at which a foot stops bearing weight in double support). */
static sw_result place_root(const sw__curve_walk_desc *d, double *values, const double *phases,
                       const double (*sole)[2][SOLE_POINTS][3]) {
    const double slope = d->slope_deg * RAD, soft = 0.5;
    const double nrm[3] = {0.0, cos(slope), -sin(slope)}, dir[3] = {0.0, sin(slope), cos(slope)};
    double along = 0.0;
    for (int f = 0; f < d->frame_count; f++) {
        double low_foot[2];
        int low_k[2];
        for (int side = 0; side < 2; side++) {
            low_foot[side] = 1e30;
            low_k[side] = 0;
            for (int k = 0; k < SOLE_POINTS; k++) {
                const double *p = sole[f][side][k];
                double h = nrm[0] * p[0] + nrm[1] * p[1] + nrm[2] * p[2];
                if (h < low_foot[side]) {
                    low_foot[side] = h;
                    low_k[side] = k;
                }
            }
        }
        double low = fmin(low_foot[0], low_foot[1]);
        if (f > 0) {
            double w[2], wsum = 0.0, step = 0.0;
            for (int side = 0; side < 2; side++) {
                double ph = side ? phases[f] : phases[f] - 0.5;
                wsum += w[side] = stance_weight(ph) * exp(-(low_foot[side] - low) / soft) + 1e-12;
            }
            for (int side = 0; side < 2; side++) {
                const double *p1 = sole[f][side][low_k[side]], *p0 = sole[f - 1][side][low_k[side]];
                double moved = dir[0] * (p1[0] - p0[0]) + dir[1] * (p1[1] - p0[1]) + dir[2] * (p1[2] - p0[2]);
                step -= w[side] / wsum * moved;
            }
            along += step;
        }
        double *out = values + (size_t)f * 66;
        out[1] = along * dir[1] - low * nrm[1];
        out[2] = along * dir[2] - low * nrm[2];
    }
    return d->treadmill ? to_belt_frame(d, values, dir) : SW_OK;
}

sw_result sw__curve_walk(const sw__curve_walk_desc *d, sw_bvh *out, sw_gen_contacts *contacts) {
    if (contacts) memset(contacts, 0, sizeof *contacts);
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    if (!d || !d->angles || !d->style || d->contact_count < 2 || !d->contact_s || d->frame_count < 1 ||
        !(d->fps > 0.0) || !isfinite(d->slope_deg) || fabs(d->slope_deg) > 60.0)
        return SW_ERROR_INVALID_ARGUMENT;
    for (int k = 0; k < d->contact_count; k++)
        if (!isfinite(d->contact_s[k]) || (k && !(d->contact_s[k] > d->contact_s[k - 1])))
            return SW_ERROR_INVALID_ARGUMENT;
    if (d->contact_s[0] > 0.0 || d->contact_s[d->contact_count - 1] < (d->frame_count - 1) / d->fps)
        return SW_ERROR_INVALID_ARGUMENT;

    sw_skeleton skel;
    sw_result r = sw_gen_standard_skeleton(&skel);
    if (r == SW_OK) r = sw_bvh_create(&skel, d->frame_count, 1.0 / d->fps, out);
    sw_skeleton_free(&skel);
    double(*sole)[2][SOLE_POINTS][3] = NULL;
    double *phases = NULL;
    if (r == SW_OK && (!(sole = malloc((size_t)d->frame_count * sizeof *sole)) ||
                       !(phases = malloc((size_t)d->frame_count * sizeof *phases))))
        r = SW_ERROR_OUT_OF_MEMORY;
    int k = 0;
    double probe[66], probe_sole[2][SOLE_POINTS][3];
    if (r == SW_OK && !frame_pose(d, 0.0, 0.0, probe, probe_sole)) r = SW_ERROR_INVALID_ARGUMENT;
    double tilt = r == SW_OK ? solve_tilt(d) : 0.0;
    if (r == SW_OK && !(fabs(tilt) <= 45.0)) r = SW_ERROR_INVALID_ARGUMENT; /* legs that cannot reach this surface */
    for (int f = 0; r == SW_OK && f < d->frame_count; f++) {
        phases[f] = phase_at(d, f / d->fps, &k);
        if (!frame_pose(d, tilt, phases[f], out->values + (size_t)f * 66, sole[f])) r = SW_ERROR_INVALID_ARGUMENT;
    }
    if (r == SW_OK) r = place_root(d, out->values, phases, (const double(*)[2][SOLE_POINTS][3])sole);
    free(sole);
    free(phases);
    if (r == SW_OK && contacts) {
        contacts->frames = malloc((size_t)d->contact_count * sizeof *contacts->frames);
        if (!contacts->frames) r = SW_ERROR_OUT_OF_MEMORY;
        for (int c = 0; r == SW_OK && c < d->contact_count; c++) {
            double fr = floor(d->contact_s[c] * d->fps + 0.5);
            if (fr >= 0.0 && fr < d->frame_count) contacts->frames[contacts->count++] = (int)fr;
        }
    }
    if (r != SW_OK) {
        sw_bvh_free(out);
        sw_gen_contacts_free(contacts);
    }
    return r;
}
