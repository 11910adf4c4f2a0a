/* Joint roles: a map file's entries, then names (role_names.c), then the hierarchy and the rest
 * pose for what names leave open, then the chest and the spine chain; checked for order
 * (docs/retarget.md, "Roles"). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/retarget.h"
#include "io/error_internal.h"
#include "retarget/retarget_internal.h"

/* What the topology reads: the rest pose, each joint's children and its subtree's extremes. */
typedef struct tree {
    const sw_skeleton *s;
    const char *name;
    sw__rest_pose rest;
    double *lowest, *highest; /* over the joint's subtree, End Sites included: world y */
    double height;            /* highest - lowest over the skeleton */
} tree;

static double dist(const double a[3], const double b[3]) {
    return sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

/* 1 when a is a strict ancestor of d. */
static int is_ancestor(const sw_skeleton *s, int a, int d) {
    for (int j = d >= 0 ? s->joints[d].parent : -1; j >= 0; j = s->joints[j].parent)
        if (j == a) return 1;
    return 0;
}

static sw_result tree_make(const sw_skeleton *s, const double *rest, const char *name, tree *t, sw_error *err) {
    memset(t, 0, sizeof *t);
    t->s = s;
    t->name = name;
    sw_result r = sw__rest_pose_make(s, rest, &t->rest);
    if (r != SW_OK) {
        sw__error_set(err, r, name, 0, 0, r == SW_ERROR_OUT_OF_MEMORY ? "out of memory" : "the rest pose holds a value that is not finite");
        return r;
    }
    t->lowest = malloc(2 * (size_t)s->joint_count * sizeof *t->lowest);
    if (!t->lowest) {
        sw__rest_pose_free(&t->rest);
        sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, name, 0, 0, "out of memory");
        return SW_ERROR_OUT_OF_MEMORY;
    }
    t->highest = t->lowest + s->joint_count;
    for (int j = 0; j < s->joint_count; j++) {
        double y = t->rest.position[j][1], e = t->rest.end[j][1];
        t->lowest[j] = fmin(y, e);
        t->highest[j] = fmax(y, e);
    }
    for (int j = s->joint_count - 1; j > 0; j--) { /* children after parents: one pass upward */
        int p = s->joints[j].parent;
        t->lowest[p] = fmin(t->lowest[p], t->lowest[j]);
        t->highest[p] = fmax(t->highest[p], t->highest[j]);
    }
    t->height = t->highest[0] - t->lowest[0];
    return SW_OK;
}

static void tree_free(tree *t) {
    sw__rest_pose_free(&t->rest);
    free(t->lowest);
}

/* ------------------------------------------------------------------------------------------
 * Chains
 * ---------------------------------------------------------------------------------------- */

#define MAX_CHAIN 64

typedef enum toward { TOWARD_LOW, TOWARD_HIGH, TOWARD_FAR } toward;

/* From `start` down its subtree, each step to the child whose subtree reaches lowest, highest,
 * or (TOWARD_FAR) farthest from `from`, up to a leaf. Coincident joints (a zero-length bone) are
 * kept once, the shallower. Returns the number of joints written to chain. */
static int chain_from(const tree *t, int start, toward how, const double from[3], int *chain) {
    const sw_skeleton *s = t->s;
    const double eps = 1e-6 * (t->height > 0 ? t->height : 1.0);
    int n = 0;
    for (int j = start; j >= 0 && n < MAX_CHAIN;) {
        if (n == 0 || dist(t->rest.position[j], t->rest.position[chain[n - 1]]) > eps) chain[n++] = j;
        int next = -1;
        double best = 0;
        for (int c = j + 1; c < s->joint_count; c++) {
            if (s->joints[c].parent != j) continue;
            double v = how == TOWARD_LOW ? -t->lowest[c] : how == TOWARD_HIGH ? t->highest[c] : 0;
            if (how == TOWARD_FAR) /* the farthest joint of the child's subtree */
                for (int d = c; d < s->joint_count; d++)
                    if (d == c || is_ancestor(s, c, d)) v = fmax(v, fmax(dist(t->rest.position[d], from), dist(t->rest.end[d], from)));
            if (next < 0 || v > best) {
                next = c;
                best = v;
            }
        }
        j = next;
    }
    return n;
}

/* The limb in a chain: the two consecutive bones that are nearly straight at rest (within 45
 * degrees, as an elbow and a knee are in every standing rest pose) and longest together; the
 * longest pair at all when no pair is straight. Returns the index of the pair's first joint,
 * or -1 when the chain has fewer than three joints. */
static int limb_in_chain(const tree *t, const int *chain, int n) {
    int best = -1, best_straight = 0;
    double best_len = 0;
    for (int i = 0; i + 2 < n; i++) {
        const double *a = t->rest.position[chain[i]], *b = t->rest.position[chain[i + 1]], *c = t->rest.position[chain[i + 2]];
        double u[3], v[3];
        for (int k = 0; k < 3; k++) {
            u[k] = b[k] - a[k];
            v[k] = c[k] - b[k];
        }
        double lu = sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]), lv = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        int straight = lu > 0 && lv > 0 && (u[0] * v[0] + u[1] * v[1] + u[2] * v[2]) / (lu * lv) > cos(45.0 * 3.14159265358979323846 / 180.0);
        if (best < 0 || straight > best_straight || (straight == best_straight && lu + lv > best_len)) {
            best = i;
            best_straight = straight;
            best_len = lu + lv;
        }
    }
    return best;
}

/* ------------------------------------------------------------------------------------------
 * Topology
 * ---------------------------------------------------------------------------------------- */

static void set_role(sw_roles *roles, sw_role r, int joint, sw_role_source how) {
    if (roles->source[r] != SW_ROLE_ABSENT) return; /* the map or a name decided it */
    roles->joint[r] = joint;
    roles->source[r] = joint >= 0 ? how : SW_ROLE_ABSENT;
}

/* The walking body's forward direction from the feet (each foot toward its toe or End Site),
 * horizontal; +Z when the feet give none. Then left = up x forward with up = +Y. */
static void left_axis(const tree *t, const int feet[2], double left[3]) {
    double f[2] = {0, 0};
    for (int k = 0; k < 2; k++) {
        int j = feet[k];
        if (j < 0) continue;
        int toe = -1;
        for (int c = j + 1; c < t->s->joint_count && toe < 0; c++)
            if (t->s->joints[c].parent == j) toe = c;
        const double *tip = toe >= 0 ? t->rest.position[toe] : t->rest.end[j];
        f[0] += tip[0] - t->rest.position[j][0];
        f[1] += tip[2] - t->rest.position[j][2];
    }
    double n = hypot(f[0], f[1]);
    if (n < 1e-9) f[0] = 0, f[1] = 1, n = 1;
    left[0] = f[1] / n; /* (0, 1, 0) x (fx, 0, fz) = (fz, 0, -fx) */
    left[1] = 0;
    left[2] = -f[0] / n;
}

/* The joint below which both legs hang: from the pelvis down while only one child reaches
 * below 30 % of the figure's height under the pelvis. The two leg children in legs[]. */
static sw_result leg_fork(const tree *t, int pelvis, int legs[2], sw_error *err) {
    const sw_skeleton *s = t->s;
    double limit = t->rest.position[pelvis][1] - 0.3 * t->height;
    for (int j = pelvis, step = 0; step < 8; step++) {
        int found[3], n = 0;
        for (int c = j + 1; c < s->joint_count; c++)
            if (s->joints[c].parent == j && t->lowest[c] < limit && n < 3) found[n++] = c;
        if (n == 2) {
            legs[0] = found[0];
            legs[1] = found[1];
            return SW_OK;
        }
        if (n > 2) {
            sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, t->name, 0, 0,
                          "more than two leg chains hang below '%s' ('%s', '%s', '%s'): two candidates for one leg (name the legs in a map file)",
                          s->joints[j].name, s->joints[found[0]].name, s->joints[found[1]].name, s->joints[found[2]].name);
            return SW_ERROR_INVALID_ARGUMENT;
        }
        if (n == 0) break;
        j = found[0];
    }
    legs[0] = legs[1] = -1;
    return SW_OK;
}

static const sw_role leg_roles[2][4] = {
    {SW_ROLE_LEFT_THIGH, SW_ROLE_LEFT_SHIN, SW_ROLE_LEFT_FOOT, SW_ROLE_LEFT_TOE},
    {SW_ROLE_RIGHT_THIGH, SW_ROLE_RIGHT_SHIN, SW_ROLE_RIGHT_FOOT, SW_ROLE_RIGHT_TOE}};
static const sw_role arm_roles[2][4] = {
    {SW_ROLE_LEFT_SHOULDER, SW_ROLE_LEFT_UPPER_ARM, SW_ROLE_LEFT_FOREARM, SW_ROLE_LEFT_HAND},
    {SW_ROLE_RIGHT_SHOULDER, SW_ROLE_RIGHT_UPPER_ARM, SW_ROLE_RIGHT_FOREARM, SW_ROLE_RIGHT_HAND}};

/* The rest of a leg below a known thigh: the next joints down its chain. */
static void leg_below_thigh(const tree *t, sw_roles *roles, int side) {
    int chain[MAX_CHAIN];
    int n = chain_from(t, roles->joint[leg_roles[side][0]], TOWARD_LOW, NULL, chain);
    for (int k = 1; k < 4; k++) set_role(roles, leg_roles[side][k], k < n ? chain[k] : -1, SW_ROLE_BY_TOPOLOGY);
}

/* Legs the names left open: the two longest downward chains from the pelvis, each's thigh and
 * shin the straight pair of longest bones, the foot and toe after them; sides from the feet. */
static sw_result legs_by_topology(const tree *t, sw_roles *roles, sw_error *err) {
    int need[2];
    for (int side = 0; side < 2; side++) need[side] = roles->joint[leg_roles[side][0]] < 0 && roles->source[leg_roles[side][0]] == SW_ROLE_ABSENT;
    if (need[0] || need[1]) {
        int legs[2];
        sw_result r = leg_fork(t, roles->joint[SW_ROLE_PELVIS], legs, err);
        if (r != SW_OK || legs[0] < 0) return r;
        int chain[2][MAX_CHAIN], n[2], at[2], feet[2];
        for (int k = 0; k < 2; k++) {
            n[k] = chain_from(t, legs[k], TOWARD_LOW, NULL, chain[k]);
            at[k] = limb_in_chain(t, chain[k], n[k]);
            feet[k] = at[k] >= 0 ? chain[k][at[k] + 2] : -1;
        }
        if (at[0] < 0 || at[1] < 0) return SW_OK;
        double left[3];
        left_axis(t, feet, left);
        const double *pelvis = t->rest.position[roles->joint[SW_ROLE_PELVIS]];
        double x[2];
        for (int k = 0; k < 2; k++) {
            const double *p = t->rest.position[chain[k][at[k]]];
            x[k] = (p[0] - pelvis[0]) * left[0] + (p[2] - pelvis[2]) * left[2];
        }
        if (x[0] == x[1]) {
            sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, t->name, 0, 0,
                          "the legs '%s' and '%s' stand side by side with neither to the left: name them in a map file",
                          t->s->joints[chain[0][at[0]]].name, t->s->joints[chain[1][at[1]]].name);
            return SW_ERROR_INVALID_ARGUMENT;
        }
        for (int k = 0; k < 2; k++) {
            int side = (x[k] > x[1 - k]) ? 0 : 1; /* the one further left is the left leg */
            if (!need[side]) continue;
            for (int q = 0; q < 4; q++) {
                int i = at[k] + q;
                set_role(roles, leg_roles[side][q], i < n[k] ? chain[k][i] : -1, SW_ROLE_BY_TOPOLOGY);
            }
        }
    }
    for (int side = 0; side < 2; side++)
        if (roles->joint[leg_roles[side][0]] >= 0) leg_below_thigh(t, roles, side);
    return SW_OK;
}

/* The neck and head the names left open: the chain from the pelvis toward the highest point;
 * the head its last joint, the neck the one before. */
static void head_by_topology(const tree *t, sw_roles *roles) {
    int chain[MAX_CHAIN];
    int pelvis = roles->joint[SW_ROLE_PELVIS];
    if (roles->joint[SW_ROLE_HEAD] >= 0) { /* the neck: the head's nearest distinct ancestor */
        int head = roles->joint[SW_ROLE_HEAD], neck = t->s->joints[head].parent;
        while (neck > pelvis && dist(t->rest.position[neck], t->rest.position[head]) < 1e-6 * t->height)
            neck = t->s->joints[neck].parent;
        set_role(roles, SW_ROLE_NECK, neck > pelvis ? neck : -1, SW_ROLE_BY_TOPOLOGY);
        return;
    }
    int n = chain_from(t, pelvis, TOWARD_HIGH, NULL, chain);
    if (n < 3) return;
    set_role(roles, SW_ROLE_HEAD, chain[n - 1], SW_ROLE_BY_TOPOLOGY);
    set_role(roles, SW_ROLE_NECK, chain[n - 2], SW_ROLE_BY_TOPOLOGY);
}

/* The arms the names left open: the two subtrees off the pelvis-neck path that reach farthest
 * to either side; in each, the upper arm and forearm the straight pair of longest bones, the
 * shoulder before them, the hand after. */
static sw_result arms_by_topology(const tree *t, sw_roles *roles, sw_error *err) {
    const sw_skeleton *s = t->s;
    int need[2];
    for (int side = 0; side < 2; side++) need[side] = roles->source[arm_roles[side][1]] == SW_ROLE_ABSENT;
    int top = roles->joint[SW_ROLE_NECK] >= 0 ? roles->joint[SW_ROLE_NECK] : roles->joint[SW_ROLE_HEAD];
    int pelvis = roles->joint[SW_ROLE_PELVIS];
    if ((!need[0] && !need[1]) || top < 0) return SW_OK;
    int feet[2] = {roles->joint[SW_ROLE_LEFT_FOOT], roles->joint[SW_ROLE_RIGHT_FOOT]};
    double left[3];
    left_axis(t, feet, left);
    int best[2] = {-1, -1}, branch[2] = {-1, -1};
    double reach[2] = {0, 0}, second[2] = {0, 0};
    for (int b = s->joints[top].parent; b >= 0; b = b == pelvis ? -1 : s->joints[b].parent) {
        if (b != pelvis && !is_ancestor(s, pelvis, b)) break;
        for (int c = b + 1; c < s->joint_count; c++) {
            if (s->joints[c].parent != b || c == top || is_ancestor(s, c, top)) continue;
            if (b == pelvis && t->lowest[c] < t->rest.position[pelvis][1] - 0.3 * t->height) continue; /* a leg */
            double most[2] = {0, 0};
            for (int d = c; d < s->joint_count; d++) {
                if (d != c && !is_ancestor(s, c, d)) continue;
                double x = (t->rest.position[d][0] - t->rest.position[b][0]) * left[0] +
                           (t->rest.position[d][2] - t->rest.position[b][2]) * left[2];
                most[0] = fmax(most[0], x);
                most[1] = fmax(most[1], -x);
            }
            for (int side = 0; side < 2; side++) {
                if (most[side] > reach[side]) {
                    second[side] = reach[side];
                    reach[side] = most[side];
                    best[side] = c;
                    branch[side] = b;
                } else if (most[side] > second[side]) {
                    second[side] = most[side];
                }
            }
        }
    }
    for (int side = 0; side < 2; side++) {
        if (!need[side] || best[side] < 0 || reach[side] < 0.1 * t->height) continue;
        if (second[side] > 0.98 * reach[side]) {
            sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, t->name, 0, 0,
                          "two candidates for the %s arm reach equally far from the spine: name the arms in a map file",
                          side ? "right" : "left");
            return SW_ERROR_INVALID_ARGUMENT;
        }
        int chain[MAX_CHAIN];
        int n = chain_from(t, best[side], TOWARD_FAR, t->rest.position[branch[side]], chain);
        int at = limb_in_chain(t, chain, n);
        if (at < 0) continue;
        set_role(roles, arm_roles[side][0], at > 0 ? chain[at - 1] : -1, SW_ROLE_BY_TOPOLOGY);
        for (int q = 1; q < 4; q++) set_role(roles, arm_roles[side][q], at + q - 1 < n ? chain[at + q - 1] : -1, SW_ROLE_BY_TOPOLOGY);
    }
    return SW_OK;
}

/* ------------------------------------------------------------------------------------------
 * The chest and the spine
 * ---------------------------------------------------------------------------------------- */

static int common_ancestor(const sw_skeleton *s, int a, int b) {
    if (a < 0) return b;
    if (b < 0) return a;
    for (int x = a; x >= 0; x = s->joints[x].parent)
        if (x == b || is_ancestor(s, x, b)) return x;
    return 0;
}

/* The chest: the joint the neck and the arms share (the neck's parent when no arm is known);
 * the spine: the joints on the path between the pelvis and the chest, bottom first. */
static sw_result chest_and_spine(const tree *t, sw_roles *roles, sw_error *err) {
    const sw_skeleton *s = t->s;
    int pelvis = roles->joint[SW_ROLE_PELVIS];
    int top = roles->joint[SW_ROLE_NECK] >= 0 ? roles->joint[SW_ROLE_NECK] : roles->joint[SW_ROLE_HEAD];
    if (roles->source[SW_ROLE_CHEST] == SW_ROLE_ABSENT && top >= 0) {
        int chest = -1;
        for (int side = 0; side < 2; side++) {
            int arm = roles->joint[arm_roles[side][0]] >= 0 ? roles->joint[arm_roles[side][0]] : roles->joint[arm_roles[side][1]];
            if (arm >= 0) chest = common_ancestor(s, chest, arm);
        }
        chest = chest >= 0 ? common_ancestor(s, chest, top) : s->joints[top].parent;
        if (chest == top) chest = s->joints[top].parent;
        if (chest >= 0 && is_ancestor(s, pelvis, chest)) set_role(roles, SW_ROLE_CHEST, chest, SW_ROLE_BY_TOPOLOGY);
    }
    int chest = roles->joint[SW_ROLE_CHEST];
    if (roles->spine_source != SW_ROLE_ABSENT || chest < 0) return SW_OK;
    int path[SW_BVH_MAX_JOINTS], n = 0;
    for (int j = s->joints[chest].parent; j >= 0 && j != pelvis; j = s->joints[j].parent) path[n++] = j;
    if (n > SW_ROLES_MAX_SPINE) {
        sw__error_set(err, SW_ERROR_LIMIT_EXCEEDED, t->name, 0, 0,
                      "%d joints between the pelvis '%s' and the chest '%s': the spine takes at most %d", n,
                      s->joints[pelvis].name, s->joints[chest].name, SW_ROLES_MAX_SPINE);
        return SW_ERROR_LIMIT_EXCEEDED;
    }
    roles->spine_count = n;
    for (int i = 0; i < n; i++) roles->spine[i] = path[n - 1 - i];
    roles->spine_source = n > 0 ? SW_ROLE_BY_TOPOLOGY : SW_ROLE_ABSENT;
    return SW_OK;
}

/* ------------------------------------------------------------------------------------------
 * The map file and the checks
 * ---------------------------------------------------------------------------------------- */

static sw_result apply_map(const sw_skeleton *s, const sw_role_map *map, const char *name, sw_roles *roles, sw_error *err) {
    for (int e = 0; map && e < map->entry_count; e++) {
        const sw_role_map_entry *m = &map->entries[e];
        int joints[SW_ROLES_MAX_SPINE];
        for (int k = 0; k < m->joint_count; k++) {
            joints[k] = sw_skeleton_find_joint(s, m->joints[k]);
            if (joints[k] < 0) {
                sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, map->name, m->line, 0,
                              "no joint named '%s' in %s (the role %s)", m->joints[k], name, sw_role_name((sw_role)m->role));
                return SW_ERROR_INVALID_ARGUMENT;
            }
        }
        if (m->role == SW_ROLE_COUNT) {
            roles->spine_count = m->joint_count;
            memcpy(roles->spine, joints, (size_t)m->joint_count * sizeof joints[0]);
            roles->spine_source = SW_ROLE_BY_MAP;
        } else {
            roles->joint[m->role] = m->joint_count ? joints[0] : -1;
            roles->source[m->role] = SW_ROLE_BY_MAP;
        }
    }
    return SW_OK;
}

/* Every pair (role, the role it must hang below). */
static const sw_role below[][2] = {
    {SW_ROLE_LEFT_SHIN, SW_ROLE_LEFT_THIGH},         {SW_ROLE_LEFT_FOOT, SW_ROLE_LEFT_SHIN},
    {SW_ROLE_LEFT_TOE, SW_ROLE_LEFT_FOOT},           {SW_ROLE_RIGHT_SHIN, SW_ROLE_RIGHT_THIGH},
    {SW_ROLE_RIGHT_FOOT, SW_ROLE_RIGHT_SHIN},        {SW_ROLE_RIGHT_TOE, SW_ROLE_RIGHT_FOOT},
    {SW_ROLE_LEFT_THIGH, SW_ROLE_PELVIS},            {SW_ROLE_RIGHT_THIGH, SW_ROLE_PELVIS},
    {SW_ROLE_CHEST, SW_ROLE_PELVIS},                 {SW_ROLE_NECK, SW_ROLE_CHEST},
    {SW_ROLE_HEAD, SW_ROLE_NECK},                    {SW_ROLE_LEFT_UPPER_ARM, SW_ROLE_LEFT_SHOULDER},
    {SW_ROLE_LEFT_FOREARM, SW_ROLE_LEFT_UPPER_ARM},  {SW_ROLE_LEFT_HAND, SW_ROLE_LEFT_FOREARM},
    {SW_ROLE_RIGHT_UPPER_ARM, SW_ROLE_RIGHT_SHOULDER}, {SW_ROLE_RIGHT_FOREARM, SW_ROLE_RIGHT_UPPER_ARM},
    {SW_ROLE_RIGHT_HAND, SW_ROLE_RIGHT_FOREARM},     {SW_ROLE_LEFT_SHOULDER, SW_ROLE_PELVIS},
    {SW_ROLE_RIGHT_SHOULDER, SW_ROLE_PELVIS},        {SW_ROLE_NECK, SW_ROLE_PELVIS},
};

static sw_result check(const sw_skeleton *s, const sw_roles *roles, const char *name, sw_error *err) {
    static const sw_role required[] = {SW_ROLE_PELVIS, SW_ROLE_LEFT_THIGH, SW_ROLE_LEFT_SHIN, SW_ROLE_LEFT_FOOT,
                                       SW_ROLE_RIGHT_THIGH, SW_ROLE_RIGHT_SHIN, SW_ROLE_RIGHT_FOOT};
    for (size_t i = 0; i < sizeof required / sizeof required[0]; i++)
        if (roles->joint[required[i]] < 0) {
            sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, name, 0, 0,
                          "no legs found: the skeleton has no %s by name or topology (name it in a map file, docs/retarget.md)",
                          sw_role_name(required[i]));
            return SW_ERROR_INVALID_ARGUMENT;
        }
    /* one role per joint */
    int slots[SW__SLOT_COUNT], n = 0;
    const char *what[SW__SLOT_COUNT];
    for (int r = 0; r < SW_ROLE_COUNT; r++)
        if (roles->joint[r] >= 0) what[n] = sw_role_name((sw_role)r), slots[n++] = roles->joint[r];
    for (int i = 0; i < roles->spine_count; i++) {
        int j = roles->spine[i];
        if (!is_ancestor(s, roles->joint[SW_ROLE_PELVIS], j) || (roles->joint[SW_ROLE_CHEST] >= 0 && !is_ancestor(s, j, roles->joint[SW_ROLE_CHEST])) ||
            (i > 0 && !is_ancestor(s, roles->spine[i - 1], j))) {
            sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, name, 0, 0,
                          "the spine joint '%s' is not on the path from the pelvis to the chest, bottom first", s->joints[j].name);
            return SW_ERROR_INVALID_ARGUMENT;
        }
        what[n] = "spine", slots[n++] = j;
    }
    for (int a = 0; a < n; a++)
        for (int b = a + 1; b < n; b++)
            if (slots[a] == slots[b]) {
                sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, name, 0, 0, "the joint '%s' has two roles, %s and %s",
                              s->joints[slots[a]].name, what[a], what[b]);
                return SW_ERROR_INVALID_ARGUMENT;
            }
    for (size_t i = 0; i < sizeof below / sizeof below[0]; i++) {
        int child = roles->joint[below[i][0]], parent = roles->joint[below[i][1]];
        if (child < 0 || parent < 0 || is_ancestor(s, parent, child)) continue;
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, name, 0, 0, "the %s '%s' does not hang below the %s '%s'",
                      sw_role_name(below[i][0]), s->joints[child].name, sw_role_name(below[i][1]), s->joints[parent].name);
        return SW_ERROR_INVALID_ARGUMENT;
    }
    return SW_OK;
}

sw_result sw_roles_find(const sw_skeleton *s, const double *rest, const sw_role_map *map, const char *name,
                        sw_roles *out, sw_error *err) {
    sw__error_clear(err);
    if (!name) name = "<skeleton>";
    if (!out) return SW_ERROR_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    for (int r = 0; r < SW_ROLE_COUNT; r++) out->joint[r] = -1;
    if (!sw_skeleton_valid(s)) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, name, 0, 0, "a malformed skeleton");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    sw_result r = apply_map(s, map, name, out, err);
    if (r == SW_OK) r = sw__roles_by_name(s, out, name, err);
    if (r != SW_OK) return r;
    set_role(out, SW_ROLE_PELVIS, 0, SW_ROLE_BY_TOPOLOGY);
    tree t;
    r = tree_make(s, rest, name, &t, err);
    if (r != SW_OK) return r;
    r = legs_by_topology(&t, out, err);
    if (r == SW_OK) head_by_topology(&t, out);
    if (r == SW_OK) r = arms_by_topology(&t, out, err);
    if (r == SW_OK) r = chest_and_spine(&t, out, err);
    tree_free(&t);
    if (r == SW_OK) r = check(s, out, name, err);
    return r;
}

int sw_roles_print(const sw_roles *roles, const sw_skeleton *s, FILE *out) {
    if (!roles || !sw_skeleton_valid(s) || !out) return 0;
    if (roles->convention[0]) fprintf(out, "  names: the %s convention\n", roles->convention);
    for (int r = 0; r < SW_ROLE_COUNT; r++) {
        int j = roles->joint[r];
        if (r == SW_ROLE_CHEST)
            for (int i = 0; i < roles->spine_count; i++)
                fprintf(out, "  %-16s %-24s %s\n", i == 0 ? "spine" : "", s->joints[roles->spine[i]].name,
                        sw_role_source_name(roles->spine_source));
        fprintf(out, "  %-16s %-24s %s\n", sw_role_name((sw_role)r), j >= 0 ? s->joints[j].name : "-",
                j >= 0 ? sw_role_source_name(roles->source[r]) : roles->source[r] == SW_ROLE_BY_MAP ? "map (none)" : "absent");
    }
    int first = 1;
    for (int j = 0; j < s->joint_count; j++) {
        int has = 0;
        for (int r = 0; r < SW_ROLE_COUNT; r++) has |= roles->joint[r] == j;
        for (int i = 0; i < roles->spine_count; i++) has |= roles->spine[i] == j;
        if (has) continue;
        fprintf(out, "%s%s", first ? "  without a role (kept at rest, unchanged): " : ", ", s->joints[j].name);
        first = 0;
    }
    if (!first) fputc('\n', out);
    return !ferror(out);
}
