/*
 * The built-in walk generator: one synthetic treadmill walk of one made-up person at one
 * slope (see docs/generator.md for the model, every parameter and the sources of the slope
 * trend). Nothing here is measured data.
 *
 * How a frame is made: the feet are designed first (stance: the foot rolls heel -> flat ->
 * ball on the inclined belt while a belt point carries it backward; swing: a smooth arc from
 * toe-off to the next heel strike with a lift that grows with slope), then the pelvis path
 * (sway, bob, rotations, and a height chosen so the stance knee bends as designed), then
 * each leg is solved analytically (two-bone IK for the hip and knee, the ankle from the
 * designed foot orientation), so the stance foot meets the belt exactly by construction.
 *
 * Angles in degrees in the channels, radians inside; lengths in cm; world Y up, walking
 * toward +Z, X to the character's left; the belt is the plane y = z * tan(slope).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/gen.h"
#include "io/error_internal.h"
#include "gen/gen_internal.h"
#include "motion/mat3.h"
#include "gen/rng.h"

#define PI 3.14159265358979323846
#define RAD (PI / 180.0)
#define DEG (180.0 / PI)

/* ------------------------------------------------------------------------------------------
 * Small vector and rotation helpers (row-major 3x3, column vectors)
 * ---------------------------------------------------------------------------------------- */

static m3 m3_zxy(double z, double x, double y) {
    m3 a = m3_axis(2, z), b = m3_axis(0, x), c = m3_axis(1, y);
    m3 ab = m3_mul(&a, &b);
    return m3_mul(&ab, &c);
}

/* The inverse of m3_zxy: angles (radians) with x in [-90, 90] degrees. */
static void m3_to_zxy(const m3 *r, double *z, double *x, double *y) {
    double sx = r->a[2][1];
    sx = sx > 1.0 ? 1.0 : (sx < -1.0 ? -1.0 : sx);
    *x = asin(sx);
    *z = atan2(-r->a[0][1], r->a[1][1]);
    *y = atan2(-r->a[2][0], r->a[2][2]);
}

static double clampd(double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); }

/* log(1 + exp(x / k)) * k without overflow: a smooth max(0, x) with rounding scale k. */
static double softplus(double x, double k) {
    return x > 0.0 ? x + k * log1p(exp(-x / k)) : k * log1p(exp(x / k));
}

/* 0 -> 0, 1 -> 1 with zero slope at both ends (cosine ease). */
static double ease(double s) {
    s = clampd(s, 0.0, 1.0);
    return 0.5 - 0.5 * cos(PI * s);
}

/* ------------------------------------------------------------------------------------------
 * People: a style of their own, drawn once per (seed, person)
 * ---------------------------------------------------------------------------------------- */

typedef struct person {
    /* level walking */
    double cycle_s, stride_cm, duty;
    double foot_x_cm, toe_out_deg[2];              /* [0] left, [1] right */
    double heel_pitch_deg, toeoff_pitch_deg;       /* foot pitch to the belt at contact/toe-off */
    double heel_rise;                              /* heel-off to toe-off, fraction of a cycle */
    double knee_hs, knee_lr, knee_ms, knee_ps;     /* designed stance knee flexion keys */
    double lift_cm, land_cm, land_lr_cm;           /* swing lift; contact placement; L-R offset */
    double tilt_deg, trunk_deg, head_deg;          /* posture */
    double yaw_deg, list_deg, sway_cm, surge_cm;   /* pelvis motion */
    double arm_swing_deg, arm_lr, arm_fwd_deg, arm_abd_deg, elbow_deg, elbow_swing_deg;
    double shrug_deg, hand_deg, forearm_twist_deg, spine_side_deg, head_side_deg, head_turn_deg;
    double lr_phase;                               /* left contact at (0.5 + lr_phase) cycles */
    double cycle_var, stride_var;                  /* cycle-to-cycle variation (relative sd) */
    /* personal gains on the common slope trend (1 = the common trend) */
    double g_hip, g_knee, g_lean, g_cycle, g_lift, g_down;
} person;

/* Ranges: see docs/generator.md ("People"). Uniform draws keep every person plausible. */
static void person_draw(uint64_t seed, int index, person *p) {
    sw__rng rng;
    sw__rng_seed(&rng, sw__rng_mix(sw__rng_mix(seed, 0x70657273u /* "pers" */), (uint64_t)index));
    p->cycle_s = sw__rng_range(&rng, 0.98, 1.22);  /* cadence 98..122 steps/min */
    p->stride_cm = sw__rng_range(&rng, 115.0, 145.0);
    p->duty = sw__rng_range(&rng, 0.60, 0.64);
    p->foot_x_cm = sw__rng_range(&rng, 5.0, 9.0);
    p->toe_out_deg[0] = sw__rng_range(&rng, 0.0, 15.0);
    p->toe_out_deg[1] = p->toe_out_deg[0] + sw__rng_range(&rng, -3.0, 3.0);
    p->heel_pitch_deg = sw__rng_range(&rng, 13.0, 21.0);
    p->toeoff_pitch_deg = -sw__rng_range(&rng, 55.0, 68.0);
    p->heel_rise = sw__rng_range(&rng, 0.20, 0.26);
    p->knee_hs = sw__rng_range(&rng, 2.0, 8.0);
    p->knee_lr = p->knee_hs + sw__rng_range(&rng, 8.0, 14.0);
    p->knee_ms = sw__rng_range(&rng, 3.0, 8.0);
    p->knee_ps = sw__rng_range(&rng, 6.0, 12.0);
    p->lift_cm = sw__rng_range(&rng, 1.0, 2.5);
    p->land_cm = sw__rng_range(&rng, -12.0, -6.0);
    p->land_lr_cm = sw__rng_range(&rng, -2.0, 2.0);
    p->tilt_deg = sw__rng_range(&rng, 2.0, 14.0);
    p->trunk_deg = sw__rng_range(&rng, -10.0, 2.0); /* the spine counters most of the tilt */
    p->head_deg = sw__rng_range(&rng, -8.0, 8.0);
    p->yaw_deg = sw__rng_range(&rng, 2.0, 6.0);
    p->list_deg = sw__rng_range(&rng, 2.0, 6.0);
    p->sway_cm = sw__rng_range(&rng, 1.5, 3.5);
    p->surge_cm = sw__rng_range(&rng, 0.5, 2.0);
    p->arm_swing_deg = sw__rng_range(&rng, 8.0, 24.0);
    p->arm_lr = sw__rng_range(&rng, -0.25, 0.25);
    p->arm_fwd_deg = sw__rng_range(&rng, -10.0, 10.0);
    p->arm_abd_deg = sw__rng_range(&rng, 3.0, 15.0);
    p->elbow_deg = sw__rng_range(&rng, 5.0, 40.0);
    p->elbow_swing_deg = sw__rng_range(&rng, 3.0, 12.0);
    p->shrug_deg = sw__rng_range(&rng, -6.0, 6.0);
    p->hand_deg = sw__rng_range(&rng, -15.0, 5.0);
    p->forearm_twist_deg = sw__rng_range(&rng, -20.0, 20.0);
    p->spine_side_deg = sw__rng_range(&rng, -3.0, 3.0);
    p->head_side_deg = sw__rng_range(&rng, -5.0, 5.0);
    p->head_turn_deg = sw__rng_range(&rng, -5.0, 5.0);
    p->lr_phase = sw__rng_range(&rng, -0.015, 0.015);
    p->cycle_var = sw__rng_range(&rng, 0.008, 0.018);
    p->stride_var = sw__rng_range(&rng, 0.006, 0.015);
    p->g_hip = sw__rng_range(&rng, 0.8, 1.2);
    p->g_knee = sw__rng_range(&rng, 0.8, 1.2);
    p->g_lean = sw__rng_range(&rng, 0.75, 1.25);
    p->g_cycle = sw__rng_range(&rng, 0.75, 1.25);
    p->g_lift = sw__rng_range(&rng, 0.75, 1.25);
    p->g_down = sw__rng_range(&rng, 0.8, 1.2);
}

/* ------------------------------------------------------------------------------------------
 * The slope trend: a person's gait parameters at slope s (degrees, uphill > 0)
 * ---------------------------------------------------------------------------------------- */

typedef struct gait {
    double cycle_s, stride_cm, duty;
    double heel_rise;                          /* fraction of the cycle from heel-off to toe-off */
    double heel_pitch, toeoff_pitch;           /* degrees, to the belt */
    double knee_hs, knee_lr, knee_ms, knee_ps; /* degrees */
    double lift_cm, land_cm;
    double tilt, trunk, arm_fwd, elbow;        /* degrees */
} gait;

/*
 * The common trend, per degree of slope, times the person's gain (g_*: 0.75-1.25). Uphill
 * (u = slope > 0) and downhill (w = -slope > 0) act separately: downhill is its own pattern,
 * not uphill mirrored. Directions follow the incline-walking literature (Lay, Hass & Gregor
 * 2006, J Biomech 39:1621; Leroux, Fung & Barbeau 2002, Gait Posture 15:64; McIntosh et al.
 * 2006, J Biomech 39:2491; Prentice et al. 2004, Gait Posture 20:255); the sizes are the
 * generator's choices within what those studies describe (docs/generator.md, "Slope"):
 * - cycle +0.8 %/deg uphill (lower cadence, as the paper's Fig. 14), +0.2 %/deg downhill;
 *   stride -0.4 %/deg uphill, -1 %/deg downhill (shorter, more careful steps downhill);
 * - stance knee flexion floors: at contact +0.9 deg/deg uphill, +0.6 downhill; loading
 *   response +0.8 uphill, +1.1 downhill (shock absorption); mid-stance +0.5 / +1.4;
 * - the foot lands 1.1 cm/deg further up the belt uphill (hip flexion at contact then grows
 *   by about 1.3 deg/deg, measured by the tests) and 0.7 cm/deg closer downhill (hip flexion
 *   at contact does not grow downhill);
 * - pelvis tilt +0.25 and spine +0.35 deg/deg uphill (trunk lean about +0.5 deg/deg, as
 *   Leroux et al.), -0.08 and -0.15 downhill (upright to slightly backward);
 * - heel pitch at contact -0.35 deg/deg uphill (flatter landing: with the tilted shank, more
 *   ankle dorsiflexion), +0.1 downhill; the heel rises earlier uphill (+0.7 % of the cycle
 *   per deg, at most 42 %) with a steeper toe-off (-0.3 deg/deg);
 * - swing clearance +6 %/deg uphill (feet lifted higher, Prentice et al.), +2 %/deg downhill.
 */
static void gait_at_slope(const person *p, double slope, gait *g) {
    double u = slope > 0.0 ? slope : 0.0, w = slope < 0.0 ? -slope : 0.0;
    g->cycle_s = p->cycle_s * (1.0 + p->g_cycle * 0.008 * u + 0.002 * w);
    g->stride_cm = p->stride_cm * (1.0 - 0.004 * u - p->g_down * 0.010 * w);
    g->duty = p->duty + 0.0015 * u + 0.002 * w;
    g->heel_pitch = p->heel_pitch_deg - 0.35 * u + 0.1 * w;
    g->toeoff_pitch = p->toeoff_pitch_deg - 0.3 * u;
    g->heel_rise = fmin(0.42, p->heel_rise + 0.007 * u);
    g->knee_hs = p->knee_hs + p->g_knee * 0.9 * u + p->g_down * 0.6 * w;
    g->knee_lr = p->knee_lr + p->g_knee * 0.8 * u + p->g_down * 1.1 * w;
    g->knee_ms = p->knee_ms + p->g_knee * 0.5 * u + p->g_down * 1.4 * w;
    g->knee_ps = p->knee_ps + 0.3 * u + 0.5 * w;
    g->lift_cm = p->lift_cm * (1.0 + p->g_lift * 0.06 * u + 0.02 * w);
    g->land_cm = p->land_cm + p->g_hip * 1.1 * u - 0.7 * w;
    g->tilt = p->tilt_deg + p->g_lean * 0.25 * u - 0.08 * w;
    g->trunk = p->trunk_deg + p->g_lean * 0.35 * u - 0.15 * w;
    g->arm_fwd = p->arm_fwd_deg - 0.3 * u;
    g->elbow = p->elbow_deg + 0.4 * u + 0.2 * w;
}

/* ------------------------------------------------------------------------------------------
 * Strides: one per foot contact, with the cycle-to-cycle variation
 * ---------------------------------------------------------------------------------------- */

typedef struct stride {
    double t_hs, dur;          /* contact time and time to the same foot's next contact, s */
    double land_cm;            /* heel position along the belt at contact (from below the root) */
    double heel_pitch, toeoff_pitch, lift_cm, knee_hs, knee_lr, knee_ms, knee_ps;
} stride;

/* Per-cycle values of the upper body, blended smoothly from one cycle to the next. */
typedef struct cycle_extra {
    double arm, trunk;
} cycle_extra;

typedef struct walk {
    const person *p;
    gait g;
    double slope;              /* radians */
    double belt_cm_s;          /* belt speed */
    double dir[3], nrm[3];     /* along the belt (uphill), belt normal */
    int n_cycles;
    stride *right, *left;      /* n_cycles each; right[k].t_hs starts cycle k */
    cycle_extra *extra;
} walk;

/* ------------------------------------------------------------------------------------------
 * The feet
 * ---------------------------------------------------------------------------------------- */

/* A foot's designed placement: ankle position, foot and toe orientations (world). */
typedef struct foot_pose {
    double ankle[3];
    m3 foot, toe;
} foot_pose;

#define FLAT_AT 0.10           /* foot flat, fraction of the cycle after contact */

static double side_x(const walk *wk, int side) { return (side ? -1.0 : 1.0) * wk->p->foot_x_cm; }

/* Foot orientation: pitched `pitch` radians (toes up > 0) to the belt, turned out by `yaw`. */
static m3 foot_rotation(const walk *wk, double pitch, double yaw) {
    m3 a = m3_axis(0, -(wk->slope + pitch)), b = m3_axis(1, yaw);
    return m3_mul(&a, &b);
}

/* Toe orientation relative to the foot: pitch `rel` about the foot's turned-out X axis. */
static m3 toe_relative(double rel, double yaw) {
    m3 a = m3_axis(1, -yaw), b = m3_axis(0, rel), c = m3_axis(1, yaw);
    m3 ab = m3_mul(&a, &b);
    return m3_mul(&ab, &c);
}

static double foot_yaw(const walk *wk, int side) {
    /* toe-out turns the left foot's toes toward +X: a negative Y rotation; the right positive */
    return (side ? 1.0 : -1.0) * wk->p->toe_out_deg[side] * RAD;
}

static double stance_pitch(const walk *wk, const stride *st, double psi);

/* Stance at cycle fraction psi in [0, duty] of stride st: the heel (then the ball) is a point
 * of the belt, carried backward at belt speed. */
static void foot_stance(const walk *wk, const stride *st, int side, double psi, foot_pose *out) {
    double yaw = foot_yaw(wk, side);
    double m = st->land_cm - wk->belt_cm_s * st->dur * psi; /* the belt point under the heel */
    double pitch = stance_pitch(wk, st, psi);
    int pivot_ball = psi >= wk->g.duty - wk->g.heel_rise;
    double rel = pivot_ball ? pitch : 0.0; /* the toes stay flat on the belt */
    out->foot = foot_rotation(wk, pitch, yaw);
    m3 tr = toe_relative(rel, yaw);
    out->toe = m3_mul(&out->foot, &tr);
    double contact[3]; /* the pivot's world position: on the belt */
    double x = side_x(wk, side);
    for (int i = 0; i < 3; i++) contact[i] = (i == 0 ? x : 0.0) + wk->dir[i] * m;
    if (!pivot_ball) {
        double heel[3] = SW__GEN_SOLE_HEEL_FOOT, h[3];
        m3_apply(&out->foot, 0, heel, h);
        for (int i = 0; i < 3; i++) out->ankle[i] = contact[i] - h[i];
    } else {
        /* the ball is where it lay when the foot was flat: heel + 18 cm along the turned foot */
        m3 flat = foot_rotation(wk, 0.0, yaw);
        double along[3] = {0.0, 0.0, SW__GEN_HEEL_BACK + SW__GEN_TOE_FORWARD}, a[3];
        m3_apply(&flat, 0, along, a);
        double toe_off[3] = {0.0, SW__GEN_TOE_UP - SW__GEN_ANKLE_HEIGHT, SW__GEN_TOE_FORWARD};
        double ball[3] = SW__GEN_SOLE_BALL_TOE, t1[3], t2[3];
        m3_apply(&out->foot, 0, toe_off, t1);
        m3_apply(&out->toe, 0, ball, t2);
        for (int i = 0; i < 3; i++) out->ankle[i] = contact[i] + a[i] - t1[i] - t2[i];
    }
}

/* Height of the lowest sole point (heel, ball, toe tip) above the belt. */
static double sole_clearance(const walk *wk, const foot_pose *fp) {
    double heel[3] = SW__GEN_SOLE_HEEL_FOOT, ball[3] = SW__GEN_SOLE_BALL_TOE, tip[3] = SW__GEN_SOLE_TIP_TOE;
    double toe_off[3] = {0.0, SW__GEN_TOE_UP - SW__GEN_ANKLE_HEIGHT, SW__GEN_TOE_FORWARD};
    double h[3], t[3], b[3], e[3];
    m3_apply(&fp->foot, 0, heel, h);
    m3_apply(&fp->foot, 0, toe_off, t);
    m3_apply(&fp->toe, 0, ball, b);
    m3_apply(&fp->toe, 0, tip, e);
    double lo = 1e30;
    for (int k = 0; k < 3; k++) {
        double pt[3];
        for (int i = 0; i < 3; i++) {
            double v = k == 0 ? h[i] : t[i] + (k == 1 ? b[i] : e[i]);
            pt[i] = fp->ankle[i] + v;
        }
        double d = pt[0] * wk->nrm[0] + pt[1] * wk->nrm[1] + pt[2] * wk->nrm[2];
        if (d < lo) lo = d;
    }
    return lo;
}

/* Cubic Hermite between p0 and p1 with tangents m0, m1 (per unit s). */
static double hermite(double p0, double m0, double p1, double m1, double s) {
    double s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * m0 + (-2 * s3 + 3 * s2) * p1 + (s3 - s2) * m1;
}

/* Pitch of the foot to the belt in stance (radians, toes up > 0): heel rocker down to flat
 * by FLAT_AT, flat, then an accelerating heel rise over the last heel_rise of stance. */
static double stance_pitch(const walk *wk, const stride *st, double psi) {
    double duty = wk->g.duty, heel_off = duty - wk->g.heel_rise;
    if (psi < FLAT_AT) return st->heel_pitch * RAD * (1.0 - ease(psi / FLAT_AT));
    if (psi < heel_off) return 0.0;
    double q = (psi - heel_off) / (duty - heel_off);
    return st->toeoff_pitch * RAD * q * sqrt(q);
}

/* Swing at s in [0, 1) from stride a's toe-off to stride b's contact: the ankle and the
 * foot pitch follow Hermite curves whose end tangents match stance (no velocity jumps), plus
 * a lift above the belt; a last guard raises the foot if a sole point would dip below. */
static void foot_swing(const walk *wk, const stride *a, const stride *b, int side, double s,
                       foot_pose *out) {
    const double eps = 1e-4;
    double duty = wk->g.duty, span = 1.0 - duty;
    foot_pose p0, p0e, p1, p1e;
    foot_stance(wk, a, side, duty, &p0);
    foot_stance(wk, a, side, duty - eps, &p0e);
    foot_stance(wk, b, side, 0.0, &p1);
    foot_stance(wk, b, side, eps, &p1e);
    /* tangents per unit s: d/dpsi_a * span at toe-off; d/dpsi_b * span * dur_a / dur_b at contact */
    double k0 = span / eps, k1 = span * a->dur / b->dur / eps;
    for (int i = 0; i < 3; i++)
        out->ankle[i] = hermite(p0.ankle[i], (p0.ankle[i] - p0e.ankle[i]) * k0, p1.ankle[i],
                                (p1e.ankle[i] - p1.ankle[i]) * k1, s);
    double b0 = stance_pitch(wk, a, duty), b0e = stance_pitch(wk, a, duty - eps);
    double b1 = stance_pitch(wk, b, 0.0), b1e = stance_pitch(wk, b, eps);
    double pitch = hermite(b0, (b0 - b0e) * k0, b1, (b1e - b1) * k1, s);
    double yaw = foot_yaw(wk, side);
    double rel = a->toeoff_pitch * RAD * (1.0 - ease(s / 0.35)); /* toes straighten early */
    out->foot = foot_rotation(wk, pitch, yaw);
    m3 tr = toe_relative(rel, yaw);
    out->toe = m3_mul(&out->foot, &tr);
    /* clearance: the lowest sole point should pass `lift` above the belt at mid-swing (the
     * minimum toe clearance); where the curve passes lower the foot is raised, through a
     * softplus (0.5 cm scale) and a window that is 0 at both ends so that nothing jumps */
    double lift = a->lift_cm + (b->lift_cm - a->lift_cm) * s;
    double want = lift * 4.0 * s * (1.0 - s);
    double q = 1.0 - 4.0 * s * (1.0 - s), window = 1.0 - q * q * q * q;
    double gap = want - sole_clearance(wk, out);
    double raise = window * softplus(gap, 0.5);
    for (int i = 0; i < 3; i++) out->ankle[i] += wk->nrm[i] * raise;
    /* a last guard: never below the belt */
    double c = sole_clearance(wk, out);
    if (c < 0.0)
        for (int i = 0; i < 3; i++) out->ankle[i] -= wk->nrm[i] * c;
}

/* Where stride j of a foot is at time t: fills the pose and returns the designed knee
 * flexion floor (degrees) the pelvis height must respect for this leg. */
static double foot_at(const walk *wk, const stride *strides, int j, int side, double t,
                      foot_pose *out) {
    const stride *st = &strides[j];
    double psi = (t - st->t_hs) / st->dur, duty = wk->g.duty;
    if (psi < duty) {
        foot_stance(wk, st, side, psi, out);
        /* designed stance knee: contact -> loading peak (0.14) -> mid-stance (0.40) -> toe-off */
        double k;
        if (psi < 0.14) k = st->knee_hs + (st->knee_lr - st->knee_hs) * ease(psi / 0.14);
        else if (psi < 0.40) k = st->knee_lr + (st->knee_ms - st->knee_lr) * ease((psi - 0.14) / 0.26);
        else k = st->knee_ms + (st->knee_ps - st->knee_ms) * ease((psi - 0.40) / (duty - 0.40));
        return k;
    }
    double s = (psi - duty) / (1.0 - duty);
    foot_swing(wk, st, &strides[j + 1], side, s, out);
    /* a swing leg only keeps the pelvis low enough to reach; the floor blends to the next
     * contact's value so the pelvis height never jumps at contact */
    return st->knee_ps + (strides[j + 1].knee_hs - st->knee_ps) * ease(s);
}

/* ------------------------------------------------------------------------------------------
 * Legs: analytic two-bone IK
 * ---------------------------------------------------------------------------------------- */

/* Hip-to-ankle distance for knee flexion k (radians). */
static double leg_reach(double k) {
    const double a = SW__GEN_THIGH, b = SW__GEN_SHIN;
    return sqrt(a * a + b * b + 2.0 * a * b * cos(k));
}

/* Solves one leg. pelvis: the root's world rotation; hip: the hip joint's world position;
 * fp: the designed foot. Writes the UpLeg, Leg, Foot and Toe channels (degrees, Z X Y). */
static void leg_solve(const m3 *pelvis, const double hip[3], const foot_pose *fp, double *upleg,
                      double *knee, double *foot, double *toe) {
    const double a = SW__GEN_THIGH, b = SW__GEN_SHIN;
    double d3[3] = {fp->ankle[0] - hip[0], fp->ankle[1] - hip[1], fp->ankle[2] - hip[2]}, v[3];
    m3_apply(pelvis, 1, d3, v); /* into the pelvis frame */
    double d = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    d = clampd(d, fabs(a - b) + 1e-6, leg_reach(0.5 * RAD)); /* never locked straight */
    double ck = clampd((d * d - a * a - b * b) / (2.0 * a * b), -1.0, 1.0);
    double k = acos(ck);
    double tb = atan2(b * sin(k), a + b * cos(k)); /* thigh-to-(hip->ankle) angle */
    double gz = atan2(v[0], -v[1]);
    double ax = atan2(-v[2], sqrt(v[0] * v[0] + v[1] * v[1])) - tb;
    upleg[0] = gz * DEG;
    upleg[1] = ax * DEG;
    upleg[2] = 0.0;
    knee[0] = 0.0;
    knee[1] = k * DEG;
    knee[2] = 0.0;
    m3 hip_loc = m3_zxy(gz, ax, 0.0), knee_loc = m3_axis(0, k);
    m3 thigh = m3_mul(pelvis, &hip_loc);
    m3 shin = m3_mul(&thigh, &knee_loc);
    m3 loc = m3_tmul(&shin, &fp->foot);
    double z, x, y;
    m3_to_zxy(&loc, &z, &x, &y);
    foot[0] = z * DEG;
    foot[1] = x * DEG;
    foot[2] = y * DEG;
    loc = m3_tmul(&fp->foot, &fp->toe);
    m3_to_zxy(&loc, &z, &x, &y);
    toe[0] = z * DEG;
    toe[1] = x * DEG;
    toe[2] = y * DEG;
}

/* ------------------------------------------------------------------------------------------
 * One frame
 * ---------------------------------------------------------------------------------------- */

#define CH(j) (3 + 3 * (j)) /* first (Z) channel of joint j >= 1; the root's Z is channel 3 */

/* Writes the 66 channels of the frame at time t (s). kr, jl: the current right cycle and
 * left stride, advanced here, so frames must be made in time order. walk_plan leaves cycles
 * past the end, so cycle k + 1 and stride j + 1 always exist. */
/* The root's height: the highest that lets each leg reach its ankle with at least the
 * designed knee flexion; a soft minimum over the legs keeps the path smooth (0.6 cm scale).
 * Fills both hips' world positions. */
static double root_height(const m3 *pelvis, const double root[3], const foot_pose fp[2], const double floor_k[2],
                          double hips[2][3]) {
    double ylim[2];
    for (int side = 0; side < 2; side++) {
        double off[3] = {(side ? -1.0 : 1.0) * SW__GEN_HIP_HALF_WIDTH, -SW__GEN_HIP_DROP, 0.0}, o[3];
        m3_apply(pelvis, 0, off, o);
        for (int i = 0; i < 3; i++) hips[side][i] = root[i] + o[i];
        double r = leg_reach(floor_k[side] * RAD);
        double dx = hips[side][0] - fp[side].ankle[0], dz = hips[side][2] - fp[side].ankle[2];
        double q = r * r - dx * dx - dz * dz;
        ylim[side] = fp[side].ankle[1] - o[1] + sqrt(q > 0.0 ? q : 0.0);
    }
    const double soft = 0.6;
    double lo = ylim[0] < ylim[1] ? ylim[0] : ylim[1];
    double height = lo - soft * log(exp(-(ylim[0] - lo) / soft) + exp(-(ylim[1] - lo) / soft));
    for (int side = 0; side < 2; side++) hips[side][1] += height;
    return height;
}

/* The trunk: forward lean split over spine and chest, the list mostly undone, the thorax
 * counter-rotating against the pelvis; neck and head keep the gaze level. */
static void trunk_pose(const person *p, double lean, double list, double tilt, double yaw, double *out) {
    out[CH(SW__J_SPINE) + 0] = -0.5 * list + p->spine_side_deg;
    out[CH(SW__J_SPINE) + 1] = 0.5 * lean;
    out[CH(SW__J_SPINE) + 2] = -0.4 * yaw;
    out[CH(SW__J_CHEST) + 0] = -0.3 * list;
    out[CH(SW__J_CHEST) + 1] = 0.5 * lean;
    out[CH(SW__J_CHEST) + 2] = -0.5 * yaw;
    double gaze = -(tilt + lean) + p->head_deg;
    out[CH(SW__J_NECK) + 0] = -0.1 * list;
    out[CH(SW__J_NECK) + 1] = 0.35 * gaze;
    out[CH(SW__J_NECK) + 2] = -0.05 * yaw;
    out[CH(SW__J_HEAD) + 0] = p->head_side_deg - p->spine_side_deg;
    out[CH(SW__J_HEAD) + 1] = 0.35 * gaze;
    out[CH(SW__J_HEAD) + 2] = -0.05 * yaw + p->head_turn_deg;
}

/* The arms swing against the legs with a small lag; the elbow bends more on the forward
 * swing. phi: the right-foot cycle phase; arm: the swing amplitude. */
static void arms_pose(const person *p, const gait *g, double phi, double arm, double tilt, double lean, double *out) {
    double lag = 2 * PI * 0.04;
    double ca = cos(2 * PI * phi - lag);
    double hang = 0.5 * (tilt + lean); /* keeps the arms near vertical when the trunk leans */
    for (int side = 0; side < 2; side++) {
        double sgn = side ? 1.0 : -1.0; /* right arm back (+X) at right contact */
        double amp = arm * (side ? 1.0 + p->arm_lr : 1.0 - p->arm_lr);
        double swing = sgn * amp * ca;
        int sh = side ? SW__J_RSHOULDER : SW__J_LSHOULDER;
        int ua = side ? SW__J_RARM : SW__J_LARM;
        int fa = side ? SW__J_RFOREARM : SW__J_LFOREARM;
        int hd = side ? SW__J_RHAND : SW__J_LHAND;
        double out_sign = side ? -1.0 : 1.0; /* abduction is +Z on the left, -Z on the right */
        out[CH(sh) + 0] = out_sign * p->shrug_deg;
        out[CH(ua) + 0] = out_sign * p->arm_abd_deg;
        out[CH(ua) + 1] = g->arm_fwd + hang + swing;
        double fwd = 0.5 - 0.5 * clampd(swing / (amp > 1e-9 ? amp : 1.0), -1.0, 1.0); /* 1 = forward */
        out[CH(fa) + 1] = -(g->elbow + p->elbow_swing_deg * fwd);
        out[CH(fa) + 2] = out_sign * (10.0 + p->forearm_twist_deg);
        out[CH(hd) + 1] = p->hand_deg;
    }
}

static void frame_make(const walk *wk, double t, int *kr, int *jl, double *out) {
    const person *p = wk->p;
    const gait *g = &wk->g;
    while (*kr + 1 < wk->n_cycles && wk->right[*kr + 1].t_hs <= t) (*kr)++;
    while (*jl + 1 < wk->n_cycles && wk->left[*jl + 1].t_hs <= t) (*jl)++;
    int k = *kr;
    double phi = (t - wk->right[k].t_hs) / wk->right[k].dur; /* right-foot cycle phase */
    double c1 = cos(2 * PI * phi), s1 = sin(2 * PI * phi), s2 = sin(4 * PI * phi);
    double blend = ease(phi);
    double arm = wk->extra[k].arm + (wk->extra[k + 1].arm - wk->extra[k].arm) * blend;
    double trunk = wk->extra[k].trunk + (wk->extra[k + 1].trunk - wk->extra[k].trunk) * blend;

    /* pelvis: sway toward the stance leg, fore-aft surge twice a cycle, yaw that brings the
     * leading hip forward, list that drops the swing side, tilt that rocks a little */
    double yaw = p->yaw_deg * c1, list = -p->list_deg * s1;
    double tilt = g->tilt + 1.0 * sin(4 * PI * phi + 0.6);
    m3 pelvis = m3_zxy(list * RAD, tilt * RAD, yaw * RAD);
    double root[3] = {-p->sway_cm * s1, 0.0, p->surge_cm * s2};

    foot_pose fp[2];
    double floor_k[2], hips[2][3];
    floor_k[0] = foot_at(wk, wk->left, *jl, 0, t, &fp[0]);
    floor_k[1] = foot_at(wk, wk->right, k, 1, t, &fp[1]);
    root[1] = root_height(&pelvis, root, fp, floor_k, hips);

    memset(out, 0, 66 * sizeof *out);
    out[0] = root[0];
    out[1] = root[1];
    out[2] = root[2];
    out[3] = list;
    out[4] = tilt;
    out[5] = yaw;
    leg_solve(&pelvis, hips[0], &fp[0], out + CH(SW__J_LUPLEG), out + CH(SW__J_LLEG),
              out + CH(SW__J_LFOOT), out + CH(SW__J_LTOE));
    leg_solve(&pelvis, hips[1], &fp[1], out + CH(SW__J_RUPLEG), out + CH(SW__J_RLEG),
              out + CH(SW__J_RFOOT), out + CH(SW__J_RTOE));
    double lean = trunk + 0.8 * sin(4 * PI * phi + 1.2);
    trunk_pose(p, lean, list, tilt, yaw, out);
    arms_pose(p, g, phi, arm, tilt, lean, out);
}

/* ------------------------------------------------------------------------------------------
 * The walk
 * ---------------------------------------------------------------------------------------- */

void sw_gen_contacts_free(sw_gen_contacts *contacts) {
    if (!contacts) return;
    free(contacts->frames);
    memset(contacts, 0, sizeof *contacts);
}

/* Draws the strides of a walk covering [-1 cycle, duration + 2 cycles]. */
static sw_result walk_plan(walk *wk, uint64_t seed, int person_index, double slope_deg,
                           double duration_s) {
    const person *p = wk->p;
    const gait *g = &wk->g;
    uint64_t sbits;
    memcpy(&sbits, &slope_deg, sizeof sbits);
    sw__rng rng;
    sw__rng_seed(&rng, sw__rng_mix(sw__rng_mix(sw__rng_mix(seed, 0x77616c6bu /* "walk" */),
                                               (uint64_t)person_index), sbits));
    /* cycles vary by at most 3 sd (clipped normal), so 0.9 * cycle bounds them from below */
    wk->n_cycles = (int)ceil((duration_s + 4.0 * g->cycle_s) / (0.9 * g->cycle_s)) + 4;
    size_t n = (size_t)wk->n_cycles;
    wk->right = calloc(n, sizeof *wk->right);
    wk->left = calloc(n, sizeof *wk->left);
    wk->extra = calloc(n, sizeof *wk->extra);
    if (!wk->right || !wk->left || !wk->extra) return SW_ERROR_OUT_OF_MEMORY;
    double t = -(1.0 + sw__rng_unit(&rng)) * g->cycle_s; /* start at a random phase */
    wk->belt_cm_s = g->stride_cm / g->cycle_s;
    double excursion = g->stride_cm * g->duty; /* belt travel under a stance foot */
    for (int k = 0; k < wk->n_cycles; k++) {
        double dur = g->cycle_s * (1.0 + p->cycle_var * sw__rng_normal(&rng));
        for (int side = 0; side < 2; side++) {
            stride *st = side ? &wk->right[k] : &wk->left[k];
            st->t_hs = side ? t : t + (0.5 + p->lr_phase) * dur;
            /* contact half an excursion ahead, so stance straddles the hip; the belt point
             * under the heel at contact varies with the stride */
            st->land_cm = 0.5 * excursion + g->land_cm + (side ? 0.0 : p->land_lr_cm) +
                          g->stride_cm * p->stride_var * sw__rng_normal(&rng);
            /* heel first: the toes must point up at contact, or the tip would dip below */
            st->heel_pitch = fmax(3.0, g->heel_pitch + 1.5 * sw__rng_normal(&rng));
            st->toeoff_pitch = g->toeoff_pitch + 2.0 * sw__rng_normal(&rng);
            st->lift_cm = g->lift_cm * (1.0 + 0.08 * sw__rng_normal(&rng));
            st->knee_hs = g->knee_hs + 1.0 * sw__rng_normal(&rng);
            st->knee_lr = g->knee_lr + 1.0 * sw__rng_normal(&rng);
            st->knee_ms = g->knee_ms + 0.5 * sw__rng_normal(&rng);
            st->knee_ps = g->knee_ps + 1.0 * sw__rng_normal(&rng);
        }
        wk->right[k].dur = dur;
        wk->extra[k].arm = p->arm_swing_deg * (1.0 + 0.05 * sw__rng_normal(&rng));
        wk->extra[k].trunk = g->trunk + 0.5 * sw__rng_normal(&rng);
        t += dur;
    }
    for (int k = 0; k < wk->n_cycles; k++) {
        /* the stride's belt travel follows its own duration: a treadmill belt runs steadily */
        if (k + 1 < wk->n_cycles) wk->left[k].dur = wk->left[k + 1].t_hs - wk->left[k].t_hs;
        else wk->left[k].dur = wk->right[k].dur;
    }
    return SW_OK;
}

/* See slopewalk_offline.h. Validates everything before allocating; on failure out and
 * contacts are left zeroed. */
sw_result sw_gen_walk(const sw_gen_desc *desc, int person_index, double slope_deg, sw_bvh *out,
                      sw_gen_contacts *contacts) {
    if (contacts) memset(contacts, 0, sizeof *contacts);
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    sw__gen_resolved rd;
    if (sw__gen_resolve(desc, &rd, NULL) != SW_OK) return SW_ERROR_INVALID_ARGUMENT; /* also NULL */
    if (person_index < 0 || person_index >= rd.people + SW__GEN_MAX_EXTRA_PEOPLE ||
        !isfinite(slope_deg) || slope_deg < -30.0 || slope_deg > 30.0)
        return SW_ERROR_INVALID_ARGUMENT;

    person p;
    person_draw(rd.seed, person_index, &p);
    walk wk;
    memset(&wk, 0, sizeof wk);
    wk.p = &p;
    gait_at_slope(&p, slope_deg, &wk.g);
    wk.slope = slope_deg * RAD;
    wk.dir[1] = sin(wk.slope);
    wk.dir[2] = cos(wk.slope);
    wk.nrm[1] = cos(wk.slope);
    wk.nrm[2] = -sin(wk.slope);

    sw_skeleton skel;
    sw_result r = sw_gen_standard_skeleton(&skel);
    if (r == SW_OK) r = sw_bvh_create(&skel, rd.frame_count, 1.0 / rd.fps, out);
    sw_skeleton_free(&skel);
    if (r == SW_OK) r = walk_plan(&wk, rd.seed, person_index, slope_deg, rd.duration_s);
    if (r == SW_OK) {
        int kr = 0, jl = 0;
        for (int f = 0; f < rd.frame_count; f++)
            frame_make(&wk, f / rd.fps, &kr, &jl, out->values + (size_t)f * 66);
    }
    if (r == SW_OK && contacts) {
        int n = 0;
        contacts->frames = malloc((size_t)wk.n_cycles * sizeof *contacts->frames);
        if (!contacts->frames) r = SW_ERROR_OUT_OF_MEMORY;
        for (int k = 0; r == SW_OK && k < wk.n_cycles; k++) {
            double fr = floor(wk.right[k].t_hs * rd.fps + 0.5); /* the nearest frame */
            if (fr >= 0.0 && fr < rd.frame_count) contacts->frames[n++] = (int)fr;
        }
        contacts->count = n;
    }
    free(wk.right);
    free(wk.left);
    free(wk.extra);
    if (r == SW_OK && rd.variant > 0) { /* the same motion on another layout */
        sw_bvh standard = *out;
        int first = 0;
        r = sw__gen_on_variant(rd.variant, &standard, out, &first);
        sw_bvh_free(&standard);
        for (int i = 0; r == SW_OK && contacts && i < contacts->count; i++) contacts->frames[i] += first;
    }
    if (r != SW_OK) {
        sw_bvh_free(out);
        sw_gen_contacts_free(contacts);
    }
    return r;
}
