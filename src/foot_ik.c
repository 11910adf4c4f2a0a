/* Foot IK on terrain (slopewalk.h, sw_character_foot_ik; docs/runtime.md, "Feet on the
 * ground"): per foot a plan (where the ankle goes and how the foot turns), then the pelvis,
 * then each leg solved analytically. No allocation; the only state is each foot's hold. */
#include <math.h>
#include <string.h>

#include "contacts.h"
#include "desc.h"
#include "ik_math.h"
#include "walk_internal.h"

/* Lengths as fractions of a leg (thigh + shin), so that the IK behaves alike in centimetres,
 * metres or inches. */
#define CLEARANCE_DEFAULT 0.02f /* the swing floor at mid-swing */
#define CORNER 0.002f           /* the rounding of the lowest-point min and the floor's max */
#define ROLL 0.012f             /* height difference over which the hold passes from heel to ball */
#define PELVIS_DOWN 0.5f        /* the pelvis moves at most this far down ... */
#define PELVIS_UP 0.25f         /* ... and this far up */
#define REACH 0.9995f           /* the longest the leg is stretched, of its length */
#define HOLD_MAX 0.3f           /* the farthest a held foot is kept from its pose; beyond, it slides */

/* The ground a foot stands on, and what becomes of the foot. */
typedef struct foot_plan {
    int grounded;           /* the ground is usable */
    float weight;           /* the stance weight */
    float floor;            /* the least height of the lowest contact point over the ground */
    float flat;             /* how far the sole is laid flat on the ground (foot-flat: 1) */
    float point[3], normal[3];
    sw__leg_world pose;     /* the leg as posed */
    float turn[4];          /* the foot's rotation toward the ground's normal, about the ankle */
    float move[3];          /* the foot's translation */
    float target[3];        /* the ankle's target */
} foot_plan;

/* 0.5 (a + b - sqrt((a - b)^2 + e^2)): min(a, b) with its corner rounded over e (at most e/2
 * below the smaller), so the lowest point's height has no kink when heel and ball swap. */
static float soft_min(float a, float b, float e) { return 0.5f * (a + b - sqrtf((a - b) * (a - b) + e * e)); }

/* max(0, x) with its corner rounded over [-e, e] (C1; exact outside). */
static float soft_lift(float x, float e) {
    if (x <= -e) return 0.0f;
    if (x >= e) return x;
    return (x + e) * (x + e) / (4.0f * e);
}

static float smooth01(float u) {
    u = u < 0.0f ? 0.0f : u > 1.0f ? 1.0f : u;
    return u * u * (3.0f - 2.0f * u);
}

/* The height over a plane (point, unit normal) along world up at (x, z): the plane's y there
 * less... the plane's y there; the normal's y is above 0.1 (checked). */
static float plane_y(const float point[3], const float normal[3], float x, float z) {
    return point[1] - (normal[0] * (x - point[0]) + normal[2] * (z - point[2])) / normal[1];
}

/* A caller's ground made usable: finite, a normal of length, pointing up. */
static int ground_usable(const sw_ground *g, float point[3], float normal[3]) {
    for (int k = 0; k < 3; k++)
        if (!isfinite(g->point[k]) || !isfinite(g->normal[k])) return 0;
    memcpy(point, g->point, 3 * sizeof *point);
    memcpy(normal, g->normal, 3 * sizeof *normal);
    if (!(sw__normalize3(normal) > 1e-6f)) return 0;
    return normal[1] > 0.1f;
}

/* The character's placement as a unit quaternion (from one of any length above 1e-6; all zeros
 * the identity). Returns 0 for a zero-length or non-finite one. */
static int placement(const float q_in[4], float q[4]) {
    float n = 0.0f;
    for (int k = 0; k < 4; k++) n += (q[k] = q_in[k]) * q_in[k];
    if (n == 0.0f) {
        q[3] = 1.0f;
        n = 1.0f;
    }
    if (!isfinite(n) || !(n > 1e-12f)) return 0;
    n = 1.0f / sqrtf(n);
    for (int k = 0; k < 4; k++) q[k] *= n;
    return 1;
}

/* Validates the input and the pose the IK reads (the legs' joints and the root). */
static sw_result check_input(const sw_character *ch, const sw_foot_ik_input *in, const float *rotations,
                             const float root[3], float place[4]) {
    if (!(in->weight >= 0.0f && in->weight <= 1.0f) || !(in->clearance >= 0.0f) || !isfinite(in->clearance))
        return SW_ERROR_INVALID_ARGUMENT;
    if (in->stance)
        for (int f = 0; f < 2; f++)
            if (!(in->stance[f] >= 0.0f && in->stance[f] <= 1.0f)) return SW_ERROR_INVALID_ARGUMENT;
    const sw_walk *w = ch->walk;
    if (!w->has_legs || (!in->stance && !w->has_contacts)) return SW_ERROR_INVALID_ARGUMENT;
    for (int k = 0; k < 3; k++)
        if (!isfinite(in->root_position[k]) || !isfinite(root[k])) return SW_ERROR_NON_FINITE;
    for (int k = 0; k < 4; k++)
        if (!isfinite(in->root_rotation[k])) return SW_ERROR_NON_FINITE;
    if (!placement(in->root_rotation, place)) return SW_ERROR_INVALID_ARGUMENT;
    for (int f = 0; f < 2; f++)
        for (int e = 0; e < w->legs[f].count; e++)
            for (int k = 0; k < 4; k++)
                if (!isfinite(rotations[4 * (size_t)w->legs[f].joints[e] + k])) return SW_ERROR_NON_FINITE;
    return SW_OK;
}

/* Where the contact point p of a foot turned by `turn` about ankle a and moved by `move` goes. */
static void moved_point(const float p[3], const float a[3], const float turn[4], const float move[3], float out[3]) {
    float r[3], d[3];
    sw__sub3(p, a, d);
    sw__quat_rotate(turn, d, r);
    out[0] = a[0] + r[0] + move[0];
    out[1] = a[1] + r[1] + move[1];
    out[2] = a[2] + r[2] + move[2];
}

/* The foot's hold on the ground while it stands (weight >= 1/2): each contact point is held
 * where it was when the hold began, the heel's hold counting while the heel is the lower
 * point, the ball's while the ball is, and the point that does not count following the held
 * foot, so the hold passes from one to the other without a jump. Adds the horizontal (along
 * the ground) correction to plan->move, by 2 weight - 1 so it starts and ends at 0. */
static void hold(sw__foot_lock *lock, foot_plan *plan, const float heel[3], const float ball[3], float leg) {
    const float w = 2.0f * plan->weight - 1.0f;
    if (w <= 0.0f) {
        lock->held = 0;
        return;
    }
    if (!lock->held) {
        lock->held = 1;
        memcpy(lock->heel, heel, sizeof lock->heel);
        memcpy(lock->ball, ball, sizeof lock->ball);
    }
    float dh[3], db[3];
    sw__sub3(heel, plan->point, dh);
    sw__sub3(ball, plan->point, db);
    float heel_low = smooth01(0.5f + (sw__dot3(db, plan->normal) - sw__dot3(dh, plan->normal)) / (2.0f * ROLL * leg));
    float c[3];
    for (int k = 0; k < 3; k++) c[k] = heel_low * (lock->heel[k] - heel[k]) + (1.0f - heel_low) * (lock->ball[k] - ball[k]);
    sw__madd3(c, -sw__dot3(c, plan->normal), plan->normal, c);
    const float far2 = sw__dot3(c, c), most = HOLD_MAX * leg;
    if (far2 > leg * leg) { /* held a leg's length away: a teleport; let go and hold anew */
        memcpy(lock->heel, heel, sizeof lock->heel);
        memcpy(lock->ball, ball, sizeof lock->ball);
        return;
    }
    if (far2 > most * most) { /* a pose that runs away from its hold drags the foot after it */
        const float k = most / sqrtf(far2);
        for (int i = 0; i < 3; i++) c[i] *= k;
    }
    for (int k = 0; k < 3; k++) {
        lock->heel[k] += (1.0f - heel_low) * (heel[k] + c[k] - lock->heel[k]);
        lock->ball[k] += heel_low * (ball[k] + c[k] - lock->ball[k]);
    }
    sw__madd3(plan->move, w, c, plan->move);
}

/* One foot's plan: the turn toward the ground, the move by the ground's height over the
 * pose's plane, the pull of the lowest contact point onto the ground, the floor under it, the
 * hold. `plane` is the pose's plane (a point and its unit normal, world). */
static void plan_foot(const sw__leg *leg, sw__foot_lock *lock, const float plane_point[3], const float plane_normal[3],
                      foot_plan *plan) {
    const float length = leg->thigh + leg->shin, *ankle = plan->pose.position[leg->ankle];
    sw__quat_between(plane_normal, plan->normal, plan->weight, plan->turn);
    if (plan->flat > 0.0f) { /* the sole, heel to ball, turned into the ground's plane */
        float sole[3], along[3], lay[4];
        sw__sub3(plan->pose.ball, plan->pose.heel, sole);
        sw__quat_rotate(plan->turn, sole, sole);
        sw__madd3(sole, -sw__dot3(sole, plan->normal), plan->normal, along);
        if (sw__normalize3(sole) > 0.0f && sw__normalize3(along) > 0.0f) {
            sw__quat_between(sole, along, plan->flat, lay);
            sw__quat_mul(lay, plan->turn, plan->turn);
        }
    }
    plan->move[0] = plan->move[2] = 0.0f;
    plan->move[1] = plane_y(plan->point, plan->normal, ankle[0], ankle[2]) -
                    plane_y(plane_point, plane_normal, ankle[0], ankle[2]);
    float heel[3], ball[3], dh[3], db[3];
    moved_point(plan->pose.heel, ankle, plan->turn, plan->move, heel);
    moved_point(plan->pose.ball, ankle, plan->turn, plan->move, ball);
    sw__sub3(heel, plan->point, dh);
    sw__sub3(ball, plan->point, db);
    float low = soft_min(sw__dot3(dh, plan->normal), sw__dot3(db, plan->normal), CORNER * length);
    float along = -plan->weight * low;                            /* the pull onto the ground */
    along += soft_lift(plan->floor - (low + along), CORNER * length); /* and never below the floor */
    sw__madd3(plan->move, along, plan->normal, plan->move);
    sw__madd3(heel, along, plan->normal, heel);
    sw__madd3(ball, along, plan->normal, ball);
    hold(lock, plan, heel, ball, length);
    sw__madd3(ankle, 1.0f, plan->move, plan->target);
}

/* The pelvis' vertical move: the feet's mean vertical move, weighted by stance (a foot in the
 * air counts 1 %), lowered where a leg cannot reach its target, held within its limits. */
static float pelvis_move(const sw__leg legs[2], const foot_plan plans[2], int *clamped) {
    float sum = 0.0f, weights = 0.0f;
    for (int f = 0; f < 2; f++) {
        if (!plans[f].grounded) continue;
        float w = plans[f].weight + 0.01f;
        sum += w * plans[f].move[1];
        weights += w;
    }
    float p = weights > 0.0f ? sum / weights : 0.0f;
    for (int f = 0; f < 2; f++) {
        if (!plans[f].grounded) continue;
        const float *hip = plans[f].pose.position[legs[f].hip];
        float d[3];
        sw__sub3(plans[f].target, hip, d);
        float r = REACH * (legs[f].thigh + legs[f].shin), across = d[0] * d[0] + d[2] * d[2];
        /* the highest the hip may go and still reach; level with the target when it is out of
         * reach sideways whatever the height (the closest the leg then comes) */
        float top = d[1] + (across < r * r ? sqrtf(r * r - across) : 0.0f);
        if (p > top) p = top;
    }
    const float length = 0.5f * (legs[0].thigh + legs[0].shin + legs[1].thigh + legs[1].shin);
    *clamped = 0;
    if (p < -PELVIS_DOWN * length) {
        p = -PELVIS_DOWN * length;
        *clamped = 1;
    } else if (p > PELVIS_UP * length) {
        p = PELVIS_UP * length;
        *clamped = 1;
    }
    return p;
}

/* The rotation taking frame (a, n) to frame (b, m) (a, b unit directions, n, m unit normals of
 * them): a onto b the shortest way, then about b until n lies on m. */
static void frame_turn(const float a[3], const float n[3], const float b[3], const float m[3], float out[4]) {
    float first[4], turned[3], twist[4];
    sw__quat_between(a, b, 1.0f, first);
    sw__quat_rotate(first, n, turned);
    sw__quat_between(turned, m, 1.0f, twist);
    sw__quat_mul(twist, first, out);
}

/* Two bones: the hip at `hip`, the ankle to `target`, the knee in the plane of the pose's knee
 * bend. Writes the world rotations of hip and knee. Returns 0 when the target was out of reach. */
static int two_bone(const sw__leg *leg, const sw__leg_world *pose, const float hip[3], const float target[3],
                    float hip_rotation[4], float knee_rotation[4]) {
    const float l1 = leg->thigh, l2 = leg->shin, *k0 = pose->position[leg->knee], *a0 = pose->position[leg->ankle],
                *h0 = pose->position[leg->hip];
    float line0[3], thigh0[3], shin0[3];
    sw__sub3(a0, h0, line0);
    sw__sub3(k0, h0, thigh0);
    sw__sub3(a0, k0, shin0);
    sw__normalize3(line0);
    for (int k = 0; k < 3; k++) { /* the bones keep their lengths */
        thigh0[k] /= l1;
        shin0[k] /= l2;
    }
    /* The plane the knee bends in: the knee's hinge turned with the hip (so a straight leg
     * knows its side too), made normal to the hip-ankle line; without a hinge (a knee that did
     * not bend in the level cycle), the plane of the pose's thigh and that line. */
    float n0[3];
    if (sw__dot3(leg->hinge, leg->hinge) > 0.0f) {
        sw__quat_rotate(pose->rotation[leg->hip], leg->hinge, n0);
        sw__madd3(n0, -sw__dot3(n0, line0), line0, n0);
    } else {
        float pole[3];
        sw__madd3(thigh0, -sw__dot3(thigh0, line0), line0, pole);
        sw__cross3(line0, pole, n0);
    }
    if (!(sw__normalize3(n0) > 0.0f)) { /* the hinge lies along the leg: keep the pose */
        memcpy(hip_rotation, pose->rotation[leg->hip], 4 * sizeof *hip_rotation);
        memcpy(knee_rotation, pose->rotation[leg->knee], 4 * sizeof *knee_rotation);
        return 1;
    }
    /* the thigh and the shin against the bend's plane normal: each bone's frame (direction,
     * normal), turned onto its new direction in the new plane */
    float thigh_n[3], shin_n[3];
    sw__madd3(n0, -sw__dot3(n0, thigh0), thigh0, thigh_n);
    sw__madd3(n0, -sw__dot3(n0, shin0), shin0, shin_n);
    sw__normalize3(thigh_n);
    sw__normalize3(shin_n);
    float line[3];
    sw__sub3(target, hip, line);
    float dist = sw__normalize3(line);
    if (!(dist > 0.0f)) memcpy(line, line0, sizeof line);
    const float longest = REACH * (l1 + l2), shortest = fabsf(l1 - l2) + 0.01f * (l1 + l2);
    int reached = dist <= longest && dist >= shortest;
    dist = dist > longest ? longest : dist < shortest ? shortest : dist;
    /* the bend's plane turned with the line: its normal off the new line, the pole in it */
    float n[3];
    sw__madd3(n0, -sw__dot3(n0, line), line, n);
    if (!(sw__normalize3(n) > 0.0f)) memcpy(n, n0, sizeof n);
    float side[3];
    sw__cross3(n, line, side); /* in the plane, normal to the line, on the knee's side */
    float a = (l1 * l1 - l2 * l2 + dist * dist) / (2.0f * dist), h2 = l1 * l1 - a * a, h = h2 > 0.0f ? sqrtf(h2) : 0.0f;
    float thigh[3], shin[3];
    for (int k = 0; k < 3; k++) thigh[k] = (a * line[k] + h * side[k]) / l1; /* unit: a^2 + h^2 = l1^2 */
    for (int k = 0; k < 3; k++) shin[k] = ((dist - a) * line[k] - h * side[k]) / l2;
    float turn[4];
    frame_turn(thigh0, thigh_n, thigh, n, turn);
    sw__quat_mul(turn, pose->rotation[leg->hip], hip_rotation);
    frame_turn(shin0, shin_n, shin, n, turn);
    sw__quat_mul(turn, pose->rotation[leg->knee], knee_rotation);
    return reached;
}

/* q becomes slerp(from, q, t), both unit, the short way. */
static void slerp_toward(const float from[4], float q[4], float t) {
    if (t >= 1.0f) return;
    float d = from[0] * q[0] + from[1] * q[1] + from[2] * q[2] + from[3] * q[3], sign = d < 0.0f ? -1.0f : 1.0f;
    d *= sign;
    float a = 1.0f - t, b = t;
    if (d < 0.9995f) {
        float angle = acosf(d), s = sinf(angle);
        a = sinf((1.0f - t) * angle) / s;
        b = sinf(t * angle) / s;
    }
    float n = 0.0f;
    for (int k = 0; k < 4; k++) {
        q[k] = a * from[k] + b * sign * q[k];
        n += q[k] * q[k];
    }
    n = 1.0f / sqrtf(n);
    for (int k = 0; k < 4; k++) q[k] *= n;
}

/* The local rotation of chain entry e whose world rotation becomes `world`, below a parent of
 * world rotation `parent`, blended from the pose's by `weight`, into the pose, on the pose's
 * hemisphere (so an engine blending it turns the short way). */
static void set_local(const sw__leg *leg, int e, const float parent[4], const float world[4], float weight,
                      float *rotations) {
    float q[4];
    sw__quat_conj_mul(parent, world, q);
    float *out = rotations + 4 * (size_t)leg->joints[e];
    slerp_toward(out, q, weight);
    if (out[0] * q[0] + out[1] * q[1] + out[2] * q[2] + out[3] * q[3] < 0.0f)
        for (int k = 0; k < 4; k++) q[k] = -q[k];
    memcpy(out, q, sizeof q);
}

sw_result sw_character_foot_ik(sw_character *ch, const sw_foot_ik_input *input, float *rotations, size_t capacity,
                               float root_position[3], sw_foot_ik_result *out) {
    sw_foot_ik_input in;
    if (!ch || !input || !rotations || !root_position || !SW__DESC_READ(&in, input)) return SW_ERROR_INVALID_ARGUMENT;
    if (capacity / 4 < (size_t)ch->model->info.joint_count) return SW_ERROR_BUFFER_TOO_SMALL;
    float place[4];
    sw_result r = check_input(ch, &in, rotations, root_position, place);
    if (r != SW_OK) return r;
    const sw_walk *w = ch->walk;
    /* The pose's plane: the slope in use through the character's origin, rising toward +Z. */
    const float angle = ch->slope * 0.017453292519943295f, local_normal[3] = {0.0f, cosf(angle), -sinf(angle)};
    float plane_normal[3];
    sw__quat_rotate(place, local_normal, plane_normal);
    foot_plan plans[2];
    for (int f = 0; f < 2; f++) {
        const sw__leg *leg = &w->legs[f];
        foot_plan *p = &plans[f];
        sw__leg_pose(leg, w->offsets, rotations, root_position, place, in.root_position, &p->pose);
        p->grounded = ground_usable(&in.ground[f], p->point, p->normal);
        float progress = 0.0f;
        p->flat = 0.0f;
        if (in.stance) {
            p->weight = in.stance[f];
        } else {
            sw__foot_phase fp;
            sw__foot_phase_at(w, f, ch->phase, &fp);
            p->weight = fp.weight;
            progress = fp.stance ? 0.0f : fp.progress;
            /* foot-flat: from the end of the heel's roll (15 % of the stance) to the heel's
             * rise (55 % on, to 70 %), the pose's own pitch before and after */
            if (fp.stance)
                p->flat = smooth01((fp.progress - 0.02f) / 0.13f) * (1.0f - smooth01((fp.progress - 0.55f) / 0.15f));
        }
        /* the floor: 0 on the ground, the clearance at mid-swing (a flat-topped bump over the
         * swing; with in->stance the swing's progress is not known and the ground is the floor) */
        float clearance = in.clearance > 0.0f ? in.clearance : CLEARANCE_DEFAULT * (leg->thigh + leg->shin);
        float bump = 4.0f * progress * (1.0f - progress);
        p->floor = in.stance ? 0.0f : clearance * (1.0f - (1.0f - bump) * (1.0f - bump)) * (1.0f - p->weight);
        if (p->grounded) plan_foot(leg, &ch->locks[f], in.root_position, plane_normal, p);
        else ch->locks[f].held = 0;
    }
    int clamped;
    float up = pelvis_move(w->legs, plans, &clamped);
    for (int f = 0; f < 2; f++) {
        const sw__leg *leg = &w->legs[f];
        foot_plan *p = &plans[f];
        if (out) {
            out->grounded[f] = p->grounded;
            out->stance_weight[f] = p->weight;
            out->reached[f] = 1;
        }
        if (!p->grounded) { /* the foot keeps its pose: its leg's rotations as they came */
            if (out) sw__madd3(p->pose.position[leg->ankle], in.weight * up, (const float[3]){0.0f, 1.0f, 0.0f},
                               out->foot_position[f]);
            continue;
        }
        float hip[3] = {p->pose.position[leg->hip][0], p->pose.position[leg->hip][1] + up, p->pose.position[leg->hip][2]};
        float hip_rotation[4], knee_rotation[4], foot_rotation[4];
        sw__quat_mul(p->turn, p->pose.rotation[leg->ankle], foot_rotation);
        int reached = two_bone(leg, &p->pose, hip, p->target, hip_rotation, knee_rotation);
        set_local(leg, leg->hip, p->pose.rotation[leg->hip - 1], hip_rotation, in.weight, rotations);
        set_local(leg, leg->knee, hip_rotation, knee_rotation, in.weight, rotations);
        set_local(leg, leg->ankle, knee_rotation, foot_rotation, in.weight, rotations);
        if (out) {
            out->reached[f] = reached;
            /* where the ankle ended: the hip, then the two bones as solved */
            float step[3], knee[3];
            sw__quat_rotate(hip_rotation, w->offsets + 3 * (size_t)leg->joints[leg->knee], step);
            sw__madd3(hip, 1.0f, step, knee);
            sw__quat_rotate(knee_rotation, w->offsets + 3 * (size_t)leg->joints[leg->ankle], step);
            sw__madd3(knee, 1.0f, step, out->foot_position[f]);
        }
    }
    /* The pelvis' move, world up, into the character's frame. */
    float moved[3], back[4] = {-place[0], -place[1], -place[2], place[3]};
    sw__quat_rotate(back, (const float[3]){0.0f, in.weight * up, 0.0f}, moved);
    for (int k = 0; k < 3; k++) root_position[k] += moved[k];
    if (out) {
        out->pelvis_offset = in.weight * up;
        out->clamped = clamped;
    }
    return SW_OK;
}
