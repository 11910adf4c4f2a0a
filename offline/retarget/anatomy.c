/* A skeleton's anatomy for the retarget: its rest pose placed, the body's axes, and each role's
 * anatomical frame, derived from the rest pose's bone directions and checked (docs/retarget.md,
 * "Frames"). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/retarget.h"
#include "io/error_internal.h"
#include "io/finite.h"
#include "motion/fk_internal.h"
#include "retarget/retarget_internal.h"

#define PI 3.14159265358979323846
#define DEG (180.0 / PI)

/* ------------------------------------------------------------------------------------------
 * The rest pose
 * ---------------------------------------------------------------------------------------- */

void sw__rest_pose_free(sw__rest_pose *p) {
    if (!p) return;
    free(p->position);
    free(p->end);
    free(p->world);
    free(p->local);
    memset(p, 0, sizeof *p);
}

sw_result sw__rest_pose_make(const sw_skeleton *s, const double *rest, sw__rest_pose *out) {
    memset(out, 0, sizeof *out);
    const size_t J = (size_t)s->joint_count;
    if (rest && sw__first_non_finite(rest, (size_t)s->channel_count) >= 0) return SW_ERROR_INVALID_ARGUMENT;
    double *own = rest ? NULL : calloc((size_t)s->channel_count + 1, sizeof *own);
    sw__fk_state *state = malloc(J * sizeof *state);
    out->position = malloc(J * sizeof *out->position);
    out->end = malloc(J * sizeof *out->end);
    out->world = malloc(J * sizeof *out->world);
    out->local = malloc(J * sizeof *out->local);
    if ((!rest && !own) || !state || !out->position || !out->end || !out->world || !out->local) {
        free(own);
        free(state);
        sw__rest_pose_free(out);
        return SW_ERROR_OUT_OF_MEMORY;
    }
    if (!rest) sw__fk_rest_frame(s, own);
    const double *frame = rest ? rest : own;
    for (size_t j = 0; j < J; j++) {
        const sw_joint *joint = &s->joints[j];
        const sw__fk_state *parent = joint->parent >= 0 ? &state[joint->parent] : NULL;
        sw__fk_place(joint, frame, parent, &state[j]);
        memcpy(out->position[j], state[j].position, sizeof out->position[j]);
        out->world[j] = state[j].rotation;
        out->local[j] = parent ? m3_tmul(&parent->rotation, &state[j].rotation) : state[j].rotation;
        if (joint->has_end_site) {
            double e[3];
            m3_apply(&state[j].rotation, 0, joint->end_site, e);
            for (int k = 0; k < 3; k++) out->end[j][k] = state[j].position[k] + e[k];
        } else {
            memcpy(out->end[j], state[j].position, sizeof out->end[j]);
        }
    }
    free(own);
    free(state);
    return SW_OK;
}

/* ------------------------------------------------------------------------------------------
 * Vectors and frames
 * ---------------------------------------------------------------------------------------- */

static double norm3(const double v[3]) { return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }
static double dot3(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

static void cross3(const double a[3], const double b[3], double out[3]) {
    double r[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    memcpy(out, r, sizeof r);
}

static m3 identity(void) {
    m3 r;
    memset(&r, 0, sizeof r);
    r.a[0][0] = r.a[1][1] = r.a[2][2] = 1.0;
    return r;
}

/* The smallest rotation that turns unit vector a onto unit vector b (about a x b; Rodrigues'
 * formula). a and b are never opposite here: the rest-pose checks keep them within 135 degrees. */
static m3 rotation_between(const double a[3], const double b[3]) {
    double v[3];
    cross3(a, b, v);
    double s2 = dot3(v, v), c = dot3(a, b);
    m3 r = identity();
    if (s2 < 1e-24) return r;
    double k = (1.0 - c) / s2;
    double vx[3][3] = {{0, -v[2], v[1]}, {v[2], 0, -v[0]}, {-v[1], v[0], 0}};
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            double sq = 0;
            for (int q = 0; q < 3; q++) sq += vx[i][q] * vx[q][j];
            r.a[i][j] += vx[i][j] + k * sq;
        }
    return r;
}

/* ------------------------------------------------------------------------------------------
 * The anatomy
 * ---------------------------------------------------------------------------------------- */

/* How a slot's frame comes from the rest pose: its bone turned minimally from a canonical
 * direction of the body (canon, in body axes: left, up, forward), or its parent slot's frame
 * (segments whose twist and pitch no bone direction fixes: head, hands, feet, toes). */
typedef struct slot_rule {
    int next[2];        /* the slot whose joint ends this slot's bone, first present wins; -1 none */
    double canon[3];    /* body axes */
    double max_deg;     /* the largest angle from canon a standing rest pose may show */
    int inherit;        /* 1: the parent slot's frame */
} slot_rule;

#define UP {0, 1, 0}
#define DOWN {0, -1, 0}
static const slot_rule rules[SW_ROLE_COUNT] = {
    [SW_ROLE_PELVIS] = {{-1, -1}, UP, 0, 0},
    [SW_ROLE_CHEST] = {{SW_ROLE_NECK, SW_ROLE_HEAD}, UP, 60, 0},
    [SW_ROLE_NECK] = {{SW_ROLE_HEAD, -1}, UP, 60, 0},
    [SW_ROLE_HEAD] = {{-1, -1}, UP, 0, 1},
    [SW_ROLE_LEFT_SHOULDER] = {{SW_ROLE_LEFT_UPPER_ARM, -1}, {1, 0, 0}, 80, 0},
    [SW_ROLE_LEFT_UPPER_ARM] = {{SW_ROLE_LEFT_FOREARM, -1}, DOWN, 135, 0},
    [SW_ROLE_LEFT_FOREARM] = {{SW_ROLE_LEFT_HAND, -1}, DOWN, 135, 0},
    [SW_ROLE_LEFT_HAND] = {{-1, -1}, DOWN, 0, 1},
    [SW_ROLE_RIGHT_SHOULDER] = {{SW_ROLE_RIGHT_UPPER_ARM, -1}, {-1, 0, 0}, 80, 0},
    [SW_ROLE_RIGHT_UPPER_ARM] = {{SW_ROLE_RIGHT_FOREARM, -1}, DOWN, 135, 0},
    [SW_ROLE_RIGHT_FOREARM] = {{SW_ROLE_RIGHT_HAND, -1}, DOWN, 135, 0},
    [SW_ROLE_RIGHT_HAND] = {{-1, -1}, DOWN, 0, 1},
    [SW_ROLE_LEFT_THIGH] = {{SW_ROLE_LEFT_SHIN, -1}, DOWN, 60, 0},
    [SW_ROLE_LEFT_SHIN] = {{SW_ROLE_LEFT_FOOT, -1}, DOWN, 60, 0},
    [SW_ROLE_LEFT_FOOT] = {{-1, -1}, DOWN, 0, 1},
    [SW_ROLE_LEFT_TOE] = {{-1, -1}, DOWN, 0, 1},
    [SW_ROLE_RIGHT_THIGH] = {{SW_ROLE_RIGHT_SHIN, -1}, DOWN, 60, 0},
    [SW_ROLE_RIGHT_SHIN] = {{SW_ROLE_RIGHT_FOOT, -1}, DOWN, 60, 0},
    [SW_ROLE_RIGHT_FOOT] = {{-1, -1}, DOWN, 0, 1},
    [SW_ROLE_RIGHT_TOE] = {{-1, -1}, DOWN, 0, 1},
};

static const char *slot_name(int slot) { return slot < SW_ROLE_COUNT ? sw_role_name((sw_role)slot) : "spine"; }

/* The slot of the nearest ancestor of joint j that has one, or -1. */
static int parent_slot(const sw__anatomy *a, int j) {
    for (int p = a->skeleton->joints[j].parent; p >= 0; p = a->skeleton->joints[p].parent)
        if (a->slot_of[p] >= 0) return a->slot_of[p];
    return -1;
}

/* Where a slot's bone ends: the joint of the first present slot in rule.next; for a spine
 * joint, the next spine joint or the chest. Returns 0 when nothing ends it. */
static int bone_end(const sw__anatomy *a, int slot, double out[3]) {
    int end = -1;
    if (slot >= SW_ROLE_COUNT) {
        int i = slot - SW_ROLE_COUNT;
        end = i + 1 < a->roles.spine_count ? a->roles.spine[i + 1] : a->roles.joint[SW_ROLE_CHEST];
    } else {
        for (int k = 0; k < 2 && end < 0; k++)
            if (rules[slot].next[k] >= 0) end = a->slot_joint[rules[slot].next[k]];
    }
    if (end < 0) return 0;
    memcpy(out, a->rest.position[end], 3 * sizeof *out);
    return 1;
}

/* Fills *err with SW_ERROR_INVALID_ARGUMENT and the message, naming the skeleton; yields the code. */
#define FAIL(err, name, ...) (sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, name, 0, 0, __VA_ARGS__), SW_ERROR_INVALID_ARGUMENT)

/* The body's left (from the right thigh to the left), up (the world's +Y, as BVH and every
 * step of the pipeline take it, made square to left) and forward (left x up). The spine's own
 * lean at rest is the spine's, not the body's: it stays in the spine's frames. */
static sw_result body_axes(sw__anatomy *a, sw_error *err) {
    const double(*p)[3] = (const double(*)[3])a->rest.position;
    const int *rj = a->roles.joint;
    double left[3], up[3] = {0, 1, 0};
    for (int k = 0; k < 3; k++) left[k] = p[rj[SW_ROLE_LEFT_THIGH]][k] - p[rj[SW_ROLE_RIGHT_THIGH]][k];
    double nl = norm3(left);
    if (nl < 1e-9 * (a->leg_length > 0 ? a->leg_length : 1.0))
        return FAIL(err, a->name, "the thighs '%s' and '%s' stand at the same place in the rest pose",
                    a->skeleton->joints[rj[SW_ROLE_LEFT_THIGH]].name, a->skeleton->joints[rj[SW_ROLE_RIGHT_THIGH]].name);
    for (int k = 0; k < 3; k++) left[k] /= nl;
    if (fabs(left[1]) > 0.5)
        return FAIL(err, a->name, "the rest pose is not standing upright (Y up): the thigh '%s' is far above or below '%s'",
                    a->skeleton->joints[rj[left[1] > 0 ? SW_ROLE_LEFT_THIGH : SW_ROLE_RIGHT_THIGH]].name,
                    a->skeleton->joints[rj[left[1] > 0 ? SW_ROLE_RIGHT_THIGH : SW_ROLE_LEFT_THIGH]].name);
    double along = dot3(up, left);
    for (int k = 0; k < 3; k++) up[k] -= along * left[k];
    double nu = norm3(up);
    for (int k = 0; k < 3; k++) up[k] /= nu;
    double forward[3];
    cross3(left, up, forward);
    for (int k = 0; k < 3; k++) {
        a->body.a[k][0] = left[k];
        a->body.a[k][1] = up[k];
        a->body.a[k][2] = forward[k];
    }
    return SW_OK;
}

/* The rest frame of one slot (its parent slot's already made), with the rest-pose checks. */
static sw_result slot_frame(sw__anatomy *a, int slot, sw_error *err) {
    int j = a->slot_joint[slot];
    int inherit = slot < SW_ROLE_COUNT ? rules[slot].inherit : 0;
    const double *canon_body = slot < SW_ROLE_COUNT ? rules[slot].canon : (const double[3])UP;
    double max_deg = slot < SW_ROLE_COUNT ? rules[slot].max_deg : 60.0;
    double end[3];
    if (slot == SW_ROLE_PELVIS) {
        a->rest_frame[slot] = a->body;
        return SW_OK;
    }
    if (inherit || !bone_end(a, slot, end)) {
        int ps = parent_slot(a, j);
        a->rest_frame[slot] = ps >= 0 ? a->rest_frame[ps] : a->body;
        return SW_OK;
    }
    double bone[3], canon[3];
    for (int k = 0; k < 3; k++) bone[k] = end[k] - a->rest.position[j][k];
    double n = norm3(bone);
    if (n < 1e-6 * a->leg_length)
        return FAIL(err, a->name, "zero-length bone in the rest pose: the %s '%s' stands where the joint after it does",
                    slot_name(slot), a->skeleton->joints[j].name);
    for (int k = 0; k < 3; k++) bone[k] /= n;
    m3_apply(&a->body, 0, canon_body, canon);
    double angle = acos(fmax(-1.0, fmin(1.0, dot3(bone, canon)))) * DEG;
    if (angle > max_deg) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, a->name, 0, 0,
                      "the rest pose is not a standing pose: the %s '%s' points %.0f degrees away from where it "
                      "hangs when standing (at most %.0f); give a standing frame as the rest pose (--rest-frame)",
                      slot_name(slot), a->skeleton->joints[j].name, angle, max_deg);
        return SW_ERROR_INVALID_ARGUMENT;
    }
    m3 turn = rotation_between(canon, bone);
    a->rest_frame[slot] = m3_mul(&turn, &a->body);
    return SW_OK;
}

/* The feet must point forward: a backward foot means the left and right names are exchanged. */
static sw_result feet_forward(const sw__anatomy *a, sw_error *err) {
    for (int side = 0; side < 2; side++) {
        int foot = a->roles.joint[side ? SW_ROLE_RIGHT_FOOT : SW_ROLE_LEFT_FOOT];
        int toe = a->roles.joint[side ? SW_ROLE_RIGHT_TOE : SW_ROLE_LEFT_TOE];
        const double *tip = toe >= 0 ? a->rest.position[toe] : a->rest.end[foot];
        double v[3], f[3] = {a->body.a[0][2], a->body.a[1][2], a->body.a[2][2]};
        for (int k = 0; k < 3; k++) v[k] = tip[k] - a->rest.position[foot][k];
        double n = norm3(v);
        if (n > 0 && dot3(v, f) < -0.2 * n)
            return FAIL(err, a->name, "the %s '%s' points backward in the rest pose (are left and right exchanged?)",
                        sw_role_name(side ? SW_ROLE_RIGHT_FOOT : SW_ROLE_LEFT_FOOT), a->skeleton->joints[foot].name);
    }
    return SW_OK;
}

static double leg_length(const sw__anatomy *a) {
    double sum = 0;
    const sw_role legs[2][3] = {{SW_ROLE_LEFT_THIGH, SW_ROLE_LEFT_SHIN, SW_ROLE_LEFT_FOOT},
                                {SW_ROLE_RIGHT_THIGH, SW_ROLE_RIGHT_SHIN, SW_ROLE_RIGHT_FOOT}};
    for (int side = 0; side < 2; side++)
        for (int k = 0; k < 2; k++) {
            const double *p = a->rest.position[a->roles.joint[legs[side][k]]], *q = a->rest.position[a->roles.joint[legs[side][k + 1]]];
            double d[3] = {q[0] - p[0], q[1] - p[1], q[2] - p[2]};
            sum += norm3(d);
        }
    return sum / 2;
}

/* Where each spine joint stands on the path from the pelvis to the chest, 0..1 by length. */
static void spine_places(sw__anatomy *a) {
    int n = a->roles.spine_count, chest = a->roles.joint[SW_ROLE_CHEST];
    double along[SW_ROLES_MAX_SPINE + 1], total = 0;
    const double *previous = a->rest.position[a->roles.joint[SW_ROLE_PELVIS]];
    for (int i = 0; i <= n; i++) {
        int j = i < n ? a->roles.spine[i] : chest;
        if (j < 0) break;
        double d[3] = {a->rest.position[j][0] - previous[0], a->rest.position[j][1] - previous[1], a->rest.position[j][2] - previous[2]};
        total += norm3(d);
        along[i] = total;
        previous = a->rest.position[j];
    }
    for (int i = 0; i < n; i++) a->spine_u[i] = total > 1e-9 * a->leg_length ? along[i] / total : (i + 1.0) / (n + 1.0);
}

/* Every joint with a slot needs three rotation channels of distinct axes (an Euler set). */
static sw_result check_channels(const sw__anatomy *a, sw_error *err) {
    for (int slot = 0; slot < SW__SLOT_COUNT; slot++) {
        int j = a->slot_joint[slot];
        if (j < 0 || sw_joint_rotation_order(&a->skeleton->joints[j], NULL)) continue;
        return FAIL(err, a->name,
                    "the %s '%s' needs three rotation channels of distinct axes to be retargeted (map the role to '-' "
                    "in a map file to leave it out)",
                    slot_name(slot), a->skeleton->joints[j].name);
    }
    return SW_OK;
}

void sw__anatomy_free(sw__anatomy *a) {
    if (!a) return;
    sw__rest_pose_free(&a->rest);
    free(a->rest_values);
    free(a->slot_of);
    memset(a, 0, sizeof *a);
}

sw_result sw__anatomy_make(const sw_skeleton *s, const double *rest, const sw_role_map *map, const char *name,
                           sw__anatomy *out, sw_error *err) {
    memset(out, 0, sizeof *out);
    out->skeleton = s;
    out->name = name;
    sw_result r = sw_roles_find(s, rest, map, name, &out->roles, err);
    if (r != SW_OK) return r;
    r = sw__rest_pose_make(s, rest, &out->rest);
    out->rest_values = calloc((size_t)s->channel_count + 1, sizeof *out->rest_values);
    out->slot_of = malloc((size_t)s->joint_count * sizeof *out->slot_of);
    if (r != SW_OK || !out->rest_values || !out->slot_of) {
        sw__anatomy_free(out);
        sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, name, 0, 0, "out of memory");
        return SW_ERROR_OUT_OF_MEMORY;
    }
    if (rest) memcpy(out->rest_values, rest, (size_t)s->channel_count * sizeof *rest);
    else sw__fk_rest_frame(s, out->rest_values);
    for (int j = 0; j < s->joint_count; j++) out->slot_of[j] = -1;
    for (int slot = 0; slot < SW__SLOT_COUNT; slot++) {
        int j = slot < SW_ROLE_COUNT ? out->roles.joint[slot]
                                     : slot - SW_ROLE_COUNT < out->roles.spine_count ? out->roles.spine[slot - SW_ROLE_COUNT] : -1;
        out->slot_joint[slot] = j;
        if (j >= 0) out->slot_of[j] = slot;
    }
    out->leg_length = leg_length(out);
    r = check_channels(out, err);
    if (r == SW_OK) r = body_axes(out, err);
    if (r == SW_OK) r = feet_forward(out, err);
    /* parents before children: joint order */
    for (int j = 0; r == SW_OK && j < s->joint_count; j++)
        if (out->slot_of[j] >= 0) r = slot_frame(out, out->slot_of[j], err);
    if (r != SW_OK) {
        sw__anatomy_free(out);
        return r;
    }
    for (int slot = 0; slot < SW__SLOT_COUNT; slot++)
        if (out->slot_joint[slot] >= 0)
            out->in_joint[slot] = m3_tmul(&out->rest.world[out->slot_joint[slot]], &out->rest_frame[slot]);
    spine_places(out);
    return SW_OK;
}
