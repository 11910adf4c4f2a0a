/* Private: a walk of the standard character driven by the sagittal angles of its legs (hip
 * flexion, knee flexion, ankle dorsiflexion over the gait cycle). Everything else is filled
 * in from a body style: pelvis motion, trunk, head, arms, the hips' frontal angles that keep
 * each foot on its track, the toes (flat on the ground while the heel rises), and the root,
 * whose height keeps the lowest sole point on the slope's surface and whose travel keeps the
 * foot on the ground from sliding. Used by the built-in generator (gen_walk.c) and by walks
 * from measured curves (gen_curves.c); docs/generator.md says what is filled in and how. */
#ifndef SW_OFFLINE_CURVE_WALK_H
#define SW_OFFLINE_CURVE_WALK_H

#include "slopewalk/offline/gen.h"

/* The parts of a walk that sagittal leg curves do not give. Degrees and cm. */
typedef struct sw__body_style {
    double tilt_rock_deg;                    /* the pelvis tilt's rocking, twice a cycle (the tilt
                                                itself is solved: see sw__curve_walk) */
    double list_deg, yaw_deg, sway_cm;       /* pelvis list (swing side drops), yaw, side sway */
    double trunk_deg;                        /* forward lean of the chest from vertical */
    double head_deg, head_side_deg, head_turn_deg, spine_side_deg;
    double arm_swing_deg, arm_lr;            /* arm swing amplitude; left/right ratio - 1 */
    double arm_fwd_deg, arm_abd_deg, elbow_deg, elbow_swing_deg;
    double shrug_deg, hand_deg, forearm_twist_deg;
    double foot_x_cm;                        /* each ankle's track: this far from the midline */
    double toe_out_deg[2];                   /* [0] left, [1] right */
} sw__body_style;

/* The body style of walks from measured curves: one plausible adult, the same for everyone. */
void sw__body_style_neutral(sw__body_style *out);

/* The sagittal angles of the right leg at `phase`, in cycles since a right heel strike
 * (phase 0, 1, 2, ... are right heel strikes; any real phase, also negative): out_deg[0] hip
 * flexion, [1] knee flexion, [2] ankle dorsiflexion, degrees. The left leg is played half a
 * cycle later: its angles at t are the function's at phase(t) - 0.5. */
typedef void (*sw__leg_angles_fn)(const void *user, double phase, double out_deg[3]);

typedef struct sw__curve_walk_desc {
    sw__leg_angles_fn angles;
    const void *user;
    /* Times (s) of the right heel strikes, increasing: contact k at contact_s[k] begins cycle
     * k. contact_s[0] <= 0 and contact_s[contact_count - 1] >= the last frame's time. */
    int contact_count;
    const double *contact_s;
    double slope_deg;                 /* the surface y = z tan(slope); uphill > 0 */
    double fps;
    int frame_count;
    const sw__body_style *style;
    /* 0: overground, the root travels and the feet on the ground stay put. 1: a treadmill
     * whose belt runs along the surface at the walk's mean speed: the same walk seen from the
     * belt's frame, so the root stays near its start and every foot on the ground rides the
     * belt backward at exactly that speed. */
    int treadmill;
} sw__curve_walk_desc;

/*
 * Makes the walk: out gets the standard skeleton and frame_count frames (sw_bvh_free);
 * the pelvis's mean forward tilt is the one that puts both feet on the surface at each heel
 * strike (the leading heel and the trailing foot's lowest sole point);
 * contacts (optional) the frames nearest to every right heel strike inside the clip.
 * Errors: SW_ERROR_INVALID_ARGUMENT (a desc that breaks the rules above, a non-finite angle,
 * legs that would need a pelvis tilted over 45 degrees to reach the surface),
 * SW_ERROR_OUT_OF_MEMORY. On failure out and contacts are zeroed.
 */
sw_result sw__curve_walk(const sw__curve_walk_desc *desc, sw_bvh *out, sw_gen_contacts *contacts);

/* A curve published heel strike to heel strike (count points, point k at phase k / (count - 1))
 * as a periodic one: the gap between its last and first point is spread linearly over the
 * stride (x_k - gap k / (count - 1)), and the last point, then equal to the first, is dropped.
 * out: count - 1 samples, sample k at phase k / (count - 1). */
void sw__periodic_from_closed(const double *samples, int count, double *out);

/* The value at phase (cycles, any real) of a periodic curve sampled at count points, sample
 * k at phase k / count: a periodic Catmull-Rom cubic (C1, through every sample). */
double sw__periodic_curve_at(const double *samples, int count, double phase);

#endif
