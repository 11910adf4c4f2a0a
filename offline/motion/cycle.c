/*
 * Gait cycles: right- and left-foot contacts by forward kinematics, the start of walking,
 * the leg weights and the medoid cycle. See docs/cycles.md for the method and its figures.
 */
#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "slopewalk/offline/motion.h"
#include "angle.h"
#include "io/error_internal.h"
#include "motion/fk_internal.h"

/* ------------------------------------------------------------------------------------------
 * Finding the feet by name
 * ---------------------------------------------------------------------------------------- */

/* Spellings seen in BVH exports (CMU Daz and 3ds Max conversions, Mixamo, Blender, the
 * generator), compared case-insensitively after any "namespace:" prefix. */
static const char *const right_names[] = {"RightFoot", "rFoot",     "R_Foot",      "Foot_R", "foot.R",
                                          "RightAnkle", "Right_Ankle", "R_Ankle", "Ankle_R", "rAnkle",
                                          "Right_Foot", "FootRight", "AnkleRight", NULL};
static const char *const left_names[] = {"LeftFoot", "lFoot",     "L_Foot",     "Foot_L", "foot.L",
                                         "LeftAnkle", "Left_Ankle", "L_Ankle", "Ankle_L", "lAnkle",
                                         "Left_Foot", "FootLeft", "AnkleLeft", NULL};

static int name_equal(const char *a, const char *b) {
    for (; *a && *b; a++, b++)
        if (tolower((unsigned char)*a) != tolower((unsigned char)*b)) return 0;
    return *a == *b;
}

int sw_skeleton_find_foot(const sw_skeleton *skeleton, int right) {
    if (!skeleton || !skeleton->joints) return -1;
    const char *const *names = right ? right_names : left_names;
    /* the list is in order of preference: "RightFoot" wins over "RightAnkle" when a
     * skeleton has both */
    for (int n = 0; names[n]; n++) {
        for (int j = 1; j < skeleton->joint_count; j++) {
            const char *name = skeleton->joints[j].name, *colon = strrchr(name, ':');
            if (name_equal(colon ? colon + 1 : name, names[n])) return j;
        }
    }
    return -1;
}

/* ------------------------------------------------------------------------------------------
 * Leg weights
 * ---------------------------------------------------------------------------------------- */


sw_result sw_leg_weights(const sw_skeleton *skeleton, int right_foot, int left_foot,
                         double *out_weights) {
    if (!out_weights || !sw_skeleton_valid(skeleton) || right_foot <= 0 || left_foot <= 0 ||
        right_foot >= skeleton->joint_count || left_foot >= skeleton->joint_count)
        return SW_ERROR_INVALID_ARGUMENT;
    const sw_joint *j = skeleton->joints;
    for (int c = 0; c < skeleton->channel_count; c++) out_weights[c] = 0.0;
    for (int k = 1; k < skeleton->joint_count; k++) {
        /* on a leg: an ancestor-or-self of a foot (below the root), or a descendant of one */
        int on_leg = 0;
        for (int a = right_foot; a > 0 && !on_leg; a = j[a].parent) on_leg = a == k;
        for (int a = left_foot; a > 0 && !on_leg; a = j[a].parent) on_leg = a == k;
        for (int a = k; a > 0 && !on_leg; a = j[a].parent) on_leg = a == right_foot || a == left_foot;
        if (!on_leg) continue;
        for (int c = 0; c < j[k].channel_count; c++)
            if (j[k].channels[c] >= SW_CHANNEL_XROTATION && j[k].channels[c] <= SW_CHANNEL_ZROTATION)
                out_weights[j[k].first_channel + c] = 1.0;
    }
    return SW_OK;
}

/* ------------------------------------------------------------------------------------------
 * Contacts
 * ---------------------------------------------------------------------------------------- */

/* Tunables, in seconds or leg lengths so that they hold for any frame rate and unit. */
#define DIR_HALF_WINDOW_S 0.5  /* walking direction: root travel over +-0.5 s (about a cycle) */
#define TRAVEL_MIN_LEGS_S 0.1  /* below 0.1 leg lengths per second the root is "in place" */
#define PEAK_HALF_WINDOW_S 0.3 /* a contact is the furthest-forward frame within +-0.3 s */
#define PEAK_DROP_LEGS 0.15    /* ... 0.15 leg lengths ahead of where it was in the swing */
#define DROP_WINDOW_S 0.7      /* how far back the swing is looked for */
#define JUMP_LEGS 0.15         /* a pose change of 0.15 leg lengths in one frame is a cut */
#define REFINE_AFTER_S 0.08    /* refinement looks this far after the furthest-forward frame */

static double hdist(const float *a, const float *b) {
    double dx = (double)a[0] - (double)b[0], dz = (double)a[2] - (double)b[2];
    return sqrt(dx * dx + dz * dz);
}

/* Sum of bone lengths from the root down to joint j. */
static double chain_length(const sw_skeleton *s, int j) {
    double len = 0.0;
    for (; j > 0; j = s->joints[j].parent) {
        const double *o = s->joints[j].offset;
        len += sqrt(o[0] * o[0] + o[1] * o[1] + o[2] * o[2]);
    }
    return len;
}

/* What contact finding reads of each frame: the positions of the root, the feet and the hips
 * (the feet's grandparents), rounded to float as sw_fk_frame gives them. */
typedef struct gait_points {
    float root[3], foot[2][3], hip[2][3]; /* [0] right, [1] left */
} gait_points;

/* The joints the points need: the chains from the root to both feet (parents precede
 * children, so placing the marked joints in index order places every parent first). */
static void mark_chains(const sw_skeleton *s, int rf, int lf, unsigned char *needed) {
    memset(needed, 0, (size_t)s->joint_count);
    for (int j = rf; j >= 0; j = s->joints[j].parent) needed[j] = 1;
    for (int j = lf; j >= 0; j = s->joints[j].parent) needed[j] = 1;
}

/* Places the joints of one frame (those marked in `needed`, or all when it is NULL) into
 * states (joint_count entries) and their float positions into pos (all joints, or NULL): the
 * computation of sw_fk_frame, so the same numbers. */
static void place_frame(const sw_skeleton *s, const double *frame, const unsigned char *needed,
                        sw__fk_state *states, float (*pos)[3]) {
    for (int j = 0; j < s->joint_count; j++) {
        if (needed && !needed[j]) continue;
        const sw_joint *joint = &s->joints[j];
        sw__fk_place(joint, frame, joint->parent < 0 ? NULL : &states[joint->parent], &states[j]);
        if (pos)
            for (int k = 0; k < 3; k++) pos[j][k] = (float)states[j].position[k];
    }
}

static void copy_point(const sw__fk_state *st, float out[3]) {
    for (int k = 0; k < 3; k++) out[k] = (float)st->position[k];
}

/* The largest change of any joint's position relative to the root between two frames'
 * positions a and b (nj x 3 floats each), squared. */
static double largest_jump(const float *a, const float *b, int nj) {
    double jump = 0.0;
    for (int j = 1; j < nj; j++) {
        double d2 = 0.0;
        for (int k = 0; k < 3; k++) {
            double d = ((double)b[3 * j + k] - (double)b[k]) - ((double)a[3 * j + k] - (double)a[k]);
            d2 += d * d;
        }
        if (d2 > jump) jump = d2;
    }
    return jump;
}

/* The frames' points by forward kinematics, one frame at a time (no clip-sized array of
 * every joint's placement). With `detect`, also the first frame of walking into *out_start:
 * after the last cut (a pose discontinuity: some joint moves relative to the root by more than
 * JUMP_LEGS leg lengths in one frame) within the first half of the clip; the CMU files jump
 * from the calibration T-pose at frame 0 to walking at 1. Those frames place every joint; the
 * others only the chains to the feet. work: joint_count states, 2 x joint_count positions and
 * joint_count marks. */
static void track_points(const sw_bvh *bvh, int rf, int lf, int detect, double leg, sw__fk_state *states,
                         float (*pos)[3], unsigned char *needed, gait_points *out, int *out_start) {
    const sw_skeleton *s = &bvh->skeleton;
    const int nj = s->joint_count, n = bvh->frame_count, half = n / 2;
    const sw_joint *j = s->joints;
    const int hips[2] = {j[rf].parent > 0 ? j[j[rf].parent].parent : -1, j[lf].parent > 0 ? j[j[lf].parent].parent : -1};
    mark_chains(s, rf, lf, needed);
    int start = 0;
    for (int f = 0; f < n; f++) {
        const double *frame = bvh->values + (size_t)f * (size_t)s->channel_count;
        int all = detect && f <= half;
        float(*cur)[3] = pos + (size_t)(f & 1) * (size_t)nj, (*prev)[3] = pos + (size_t)((f + 1) & 1) * (size_t)nj;
        place_frame(s, frame, all ? NULL : needed, states, all ? cur : NULL);
        if (all && f >= 1 && sqrt(largest_jump(prev[0], cur[0], nj)) > JUMP_LEGS * leg) start = f;
        gait_points *g = &out[f];
        copy_point(&states[0], g->root);
        copy_point(&states[rf], g->foot[0]);
        copy_point(&states[lf], g->foot[1]);
        for (int side = 0; side < 2; side++) {
            if (hips[side] >= 0) copy_point(&states[hips[side]], g->hip[side]);
            else memset(g->hip[side], 0, sizeof g->hip[side]);
        }
    }
    *out_start = start;
}

/* The facing direction (horizontal unit vector) from the hips over frames [first, n): the
 * left-minus-right hip vector crossed with up. The hip joints are the feet's grandparents
 * (hip > knee > ankle); without them, +Z. */
static void facing_direction(const sw_bvh *bvh, const gait_points *pts, int first, int rf, int lf, double out[2]) {
    const sw_joint *j = bvh->skeleton.joints;
    int rh = j[rf].parent > 0 ? j[j[rf].parent].parent : -1;
    int lh = j[lf].parent > 0 ? j[j[lf].parent].parent : -1;
    out[0] = 0.0;
    out[1] = 1.0;
    if (rh <= 0 || lh <= 0 || rh == lh) return;
    double sx = 0.0, sz = 0.0;
    for (int f = first; f < bvh->frame_count; f++) {
        double lr[3];
        for (int k = 0; k < 3; k++) lr[k] = (double)pts[f].hip[1][k] - (double)pts[f].hip[0][k];
        /* (lr) x (0, 1, 0) = (-lr_z, 0, lr_x) */
        sx += -lr[2];
        sz += lr[0];
    }
    double n = sqrt(sx * sx + sz * sz);
    if (n > 0.0) {
        out[0] = sx / n;
        out[1] = sz / n;
    }
}

/* The tilt (radians, uphill > 0) of the surface the foot stands on after the peak at frame
 * `peak`, or NAN where the clip ends too soon: overground the stance foot rests (tilt 0); on a
 * treadmill it rides the belt backward, so its travel during foot-flat, 0.13-0.33 s after the
 * peak, runs along the belt. g: forward position over the ground, h: height. */
static double stance_tilt(const double *g, const double *h, int peak, int n, double fps, double leg) {
    int a = peak + (int)lround(0.13 * fps), b = peak + (int)lround(0.33 * fps);
    if (b >= n || b <= a) return NAN;
    double dh = g[b] - g[a], dy = h[b] - h[a];
    return -dh > 0.05 * leg ? atan2(-dy, -dh) : 0.0;
}

/* The frame after a furthest-forward peak at which the foot has landed: the furthest-forward
 * frame comes a little before the landing (the swing foot already moves back relative to the
 * pelvis to meet the ground: 3-6 frames at 120 fps on the generator's walks). The landing is
 * where the foot's velocity normal to the stance surface is highest (its fall stopped by the
 * ground) within REFINE_AFTER_S after the peak; the velocity at f is the step to the next
 * frame (f -> f + 1, at 120 fps), so f is the last frame of the fall. After the landing the
 * ankle falls again as the foot rolls flat, so the window is kept shorter than the heel
 * rocker (about 0.1 s). Returns -1 when the window runs past the clip's end. */
static int refine_contact(const double *g, const double *h, int peak, int first, int n, double fps,
                          double tilt) {
    int k = (int)lround(fps / 120.0);
    if (k < 1) k = 1;
    double cs = cos(tilt), sn = sin(tilt), best = -INFINITY;
    int last = peak + (int)lround(REFINE_AFTER_S * fps), at = peak;
    if (last + 1 >= n) return -1; /* the landing may lie past the clip's end: not a contact */
    for (int f = peak; f <= last && f < n; f++) {
        int a = f - k + 1 < first ? first : f - k + 1, b = f + k >= n ? n - 1 : f + k;
        if (b <= a) break;
        double vh = (g[b] - g[a]) / (b - a), vy = (h[b] - h[a]) / (b - a), vn = vy * cs - vh * sn;
        if (vn > best) {
            best = vn;
            at = f;
        }
    }
    return at;
}

static int cmp_double(const void *x, const void *y) {
    double a = *(const double *)x, b = *(const double *)y;
    return (a > b) - (a < b);
}

/* Contacts of one foot into out (capacity frame_count); returns their count. s: the foot's
 * forward position relative to the root along the walking direction; g: its forward position
 * over the ground; h: its height; tilts: scratch of frame_count values. */
static int find_contacts(const double *s, const double *g, const double *h, int first, int n,
                         double fps, double leg, int *out, double *tilts) {
    int half = (int)lround(PEAK_HALF_WINDOW_S * fps), drop_w = (int)lround(DROP_WINDOW_S * fps);
    if (half < 1) half = 1;
    int count = 0;
    for (int f = first + 1; f < n - 1; f++) {
        if (!(s[f] > s[f - 1] && s[f] >= s[f + 1])) continue; /* an interior local maximum */
        int is_max = 1;
        for (int q = f - half; q <= f + half && is_max; q++)
            if (q >= first && q < n && q != f && (s[q] > s[f] || (s[q] == s[f] && q < f))) is_max = 0;
        if (!is_max) continue;
        /* a contact ends a swing: the foot came from well behind within the last DROP_WINDOW_S.
         * This also rejects a "peak" at the start of the clip that only the start cut makes
         * (the CMU files blend from the T-pose into the walk over frames 1-4). */
        double lo_before = s[f];
        for (int q = f - drop_w; q < f; q++)
            if (q >= first && s[q] < lo_before) lo_before = s[q];
        if (s[f] - lo_before < PEAK_DROP_LEGS * leg) continue;
        out[count++] = f;
    }
    /* one surface for the clip: the median of the stance tilts that can be measured, so that a
     * contact near the clip's end, whose stance is cut off, is refined like the others */
    int nt = 0;
    for (int i = 0; i < count; i++) {
        double t = stance_tilt(g, h, out[i], n, fps, leg);
        if (!isnan(t)) tilts[nt++] = t;
    }
    double tilt = 0.0;
    if (nt > 0) {
        qsort(tilts, (size_t)nt, sizeof *tilts, cmp_double);
        tilt = nt % 2 ? tilts[nt / 2] : 0.5 * (tilts[nt / 2 - 1] + tilts[nt / 2]);
    }
    int kept = 0;
    for (int i = 0; i < count; i++) {
        int c = refine_contact(g, h, out[i], first, n, fps, tilt);
        if (c >= 0 && (kept == 0 || c > out[kept - 1])) out[kept++] = c;
    }
    return kept;
}

void sw_gait_free(sw_gait *gait) {
    if (!gait) return;
    free(gait->contacts);
    free(gait->left_contacts);
    memset(gait, 0, sizeof *gait);
}

static int resolve_foot(const sw_skeleton *s, const char *name, int right, const char *clip,
                        sw_error *err) {
    int j = name ? sw_skeleton_find_joint(s, name) : sw_skeleton_find_foot(s, right);
    if (j > 0) return j;
    if (name)
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, clip, 0, 0,
                      "no joint named '%s' below the root for the %s foot", name, right ? "right" : "left");
    else
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, clip, 0, 0,
                      "found no %s-foot joint (tried %s, %s, %s, ... case-insensitively); name it "
                      "with --%s-foot JOINT",
                      right ? "right" : "left", right ? "RightFoot" : "LeftFoot", right ? "rFoot" : "lFoot",
                      right ? "RightAnkle" : "LeftAnkle", right ? "right" : "left");
    return -1;
}

/* The arguments checked and the feet resolved (options' names or by name). */
static sw_result check_clip(const sw_bvh *bvh, const sw_cycle_options *o, const char *clip, int *out_rf, int *out_lf,
                            sw_error *err) {
    if (!bvh || !sw_skeleton_valid(&bvh->skeleton) || bvh->frame_count < 2 || !bvh->values ||
        !(bvh->frame_time > 0.0)) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, clip, 0, 0,
                      "not a clip with a valid skeleton, at least 2 frames and a frame time");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    *out_rf = resolve_foot(&bvh->skeleton, o->right_foot, 1, clip, err);
    if (*out_rf < 0) return SW_ERROR_INVALID_ARGUMENT;
    *out_lf = resolve_foot(&bvh->skeleton, o->left_foot, 0, clip, err);
    if (*out_lf < 0) return SW_ERROR_INVALID_ARGUMENT;
    if (o->right_contact_count < 0 || (o->right_contact_count > 0 && !o->right_contacts)) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, clip, 0, 0, "known contacts: %d given without frames",
                      o->right_contact_count);
        return SW_ERROR_INVALID_ARGUMENT;
    }
    for (int i = 0; i < o->right_contact_count; i++)
        if (o->right_contacts[i] < 0 || o->right_contacts[i] >= bvh->frame_count ||
            (i > 0 && o->right_contacts[i] <= o->right_contacts[i - 1])) {
            sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, clip, 0, 0,
                          "known contact %d (frame %d) is outside the clip's %d frames or out of order", i,
                          o->right_contacts[i], bvh->frame_count);
            return SW_ERROR_INVALID_ARGUMENT;
        }
    if (o->first_frame < -1 || o->first_frame >= bvh->frame_count - 1) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, clip, 0, 0,
                      "first frame %d is outside the clip's %d frames", o->first_frame, bvh->frame_count);
        return SW_ERROR_INVALID_ARGUMENT;
    }
    return SW_OK;
}

/* One foot's signals from frame `first` on (side 0 right, 1 left): sig, its position ahead of
 * the root along the walking direction; ground, its position along that direction; height.
 * The walking direction at f is the root's travel over about a cycle around f, or the facing
 * direction where the root stays in place (treadmill, standing); near the clip's ends the
 * window is shifted inside rather than cut, so that it still spans a cycle and a treadmill
 * walker's surge within the stride averages out. */
static void foot_signals(const sw_bvh *bvh, const gait_points *pts, int first, int side, double leg,
                         const double facing[2], double *sig, double *ground, double *height) {
    int n = bvh->frame_count;
    double fps = 1.0 / bvh->frame_time;
    int half = (int)lround(DIR_HALF_WINDOW_S * fps);
    if (half < 1) half = 1;
    for (int f = first; f < n; f++) {
        int a = f - half < first ? first : f - half, b = a + 2 * half >= n ? n - 1 : a + 2 * half;
        a = b - 2 * half < first ? first : b - 2 * half;
        const float *ra = pts[a].root, *rb = pts[b].root;
        double dist = hdist(ra, rb), dir[2] = {facing[0], facing[1]};
        if (b > a && dist > TRAVEL_MIN_LEGS_S * leg * (b - a) / fps) {
            dir[0] = ((double)rb[0] - (double)ra[0]) / dist;
            dir[1] = ((double)rb[2] - (double)ra[2]) / dist;
        }
        const float *foot = pts[f].foot[side], *root = pts[f].root;
        sig[f] = ((double)foot[0] - (double)root[0]) * dir[0] + ((double)foot[2] - (double)root[2]) * dir[1];
        ground[f] = (double)foot[0] * dir[0] + (double)foot[2] * dir[1];
        height[f] = foot[1];
    }
}

sw_result sw_gait_find(const sw_bvh *bvh, const sw_cycle_options *options, sw_gait *out,
                       sw_error *err) {
    static const sw_cycle_options defaults;
    const sw_cycle_options *o = options ? options : &defaults;
    const char *clip = o->name ? o->name : "<bvh>";
    sw__error_clear(err);
    if (!out) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, clip, 0, 0, "no output given");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    memset(out, 0, sizeof *out);
    int rf, lf;
    sw_result r = check_clip(bvh, o, clip, &rf, &lf, err);
    if (r != SW_OK) return r;
    const sw_skeleton *sk = &bvh->skeleton;
    const int n = bvh->frame_count, nj = sk->joint_count;
    double fps = 1.0 / bvh->frame_time;
    double leg = 0.5 * (chain_length(sk, rf) + chain_length(sk, lf));
    if (!(leg > 0.0)) leg = 1.0;

    /* Every block at once: the points (n x 60 bytes), the signals (n x 4 doubles), the
     * contacts, and the placement work (a few KB). Sizes are capped by the reader's caps. */
    gait_points *pts = malloc((size_t)n * sizeof *pts);
    sw__fk_state *states = malloc((size_t)nj * sizeof *states);
    float(*pos)[3] = malloc(2 * (size_t)nj * sizeof *pos);
    unsigned char *needed = malloc((size_t)nj);
    double *sig = malloc((size_t)n * 4 * sizeof *sig);
    int *rc = malloc((size_t)n * sizeof *rc), *lc = malloc((size_t)n * sizeof *lc);
    if (!pts || !states || !pos || !needed || !sig || !rc || !lc) {
        free(pts);
        free(states);
        free(pos);
        free(needed);
        free(sig);
        free(rc);
        free(lc);
        sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, clip, 0, 0, "out of memory");
        return SW_ERROR_OUT_OF_MEMORY;
    }
    int start = 0;
    track_points(bvh, rf, lf, o->first_frame == 0, leg, states, pos, needed, pts, &start);
    free(states);
    free(pos);
    free(needed);
    int first = o->first_frame > 0 ? o->first_frame : (o->first_frame == 0 ? start : 0);
    double *height = sig + n, *ground = sig + 2 * (size_t)n, *tilts = sig + 3 * (size_t)n;
    double facing[2];
    facing_direction(bvh, pts, first, rf, lf, facing);
    int counts[2];
    for (int side = 0; side < 2; side++) {
        foot_signals(bvh, pts, first, side, leg, facing, sig, ground, height);
        counts[side] = find_contacts(sig, ground, height, first, n, fps, leg, side ? lc : rc, tilts);
    }
    free(pts);
    free(sig);
    if (o->right_contact_count > 0) {
        memcpy(rc, o->right_contacts, (size_t)o->right_contact_count * sizeof *rc);
        counts[0] = o->right_contact_count;
    }
    if (counts[0] < 2) {
        free(rc);
        free(lc);
        sw__error_set(err, SW_ERROR_FRAME_MISMATCH, clip, 0, 0,
                      "found %d right-foot contact%s, a cycle needs 2", counts[0], counts[0] == 1 ? "" : "s");
        return SW_ERROR_FRAME_MISMATCH;
    }
    out->right_foot = rf;
    out->left_foot = lf;
    out->first_frame = first;
    out->contact_count = counts[0];
    out->contacts = rc;
    out->left_contact_count = counts[1];
    out->left_contacts = lc;
    return SW_OK;
}

/* ------------------------------------------------------------------------------------------
 * The representative cycle
 * ---------------------------------------------------------------------------------------- */

/* Channel c of a cycle [c0, c1] at phase u in [0, 1], by linear interpolation; angles are
 * interpolated along the shorter arc so that a +-180 wrap does not blend through 0. */
static double sample_at(const sw_bvh *bvh, int c0, int c1, int c, double u) {
    double x = c0 + u * (c1 - c0);
    int f = (int)floor(x);
    if (f >= c1) f = c1 - 1;
    double t = x - f;
    size_t nc = (size_t)bvh->skeleton.channel_count;
    double a = bvh->values[(size_t)f * nc + (size_t)c], b = bvh->values[(size_t)(f + 1) * nc + (size_t)c];
    return a + t * sw__angle_wrap(b - a);
}

sw_result sw_gait_representative(const sw_bvh *bvh, const sw_gait *gait, const double *weights,
                                 int *out_cycle, sw_error *err) {
    sw__error_clear(err);
    if (out_cycle) *out_cycle = 0;
    if (!bvh || !gait || !out_cycle || !sw_skeleton_valid(&bvh->skeleton) || !bvh->values ||
        (gait->contact_count > 0 && !gait->contacts)) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, "", 0, 0, "no clip, gait or output given");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    if (gait->contact_count < 2) {
        sw__error_set(err, SW_ERROR_FRAME_MISMATCH, "", 0, 0,
                      "found %d right-foot contact%s, a cycle needs 2", gait->contact_count,
                      gait->contact_count == 1 ? "" : "s");
        return SW_ERROR_FRAME_MISMATCH;
    }
    for (int i = 0; i < gait->contact_count; i++)
        if (gait->contacts[i] < 0 || gait->contacts[i] >= bvh->frame_count ||
            (i > 0 && gait->contacts[i] <= gait->contacts[i - 1])) {
            sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, "", 0, 0,
                          "contact %d (frame %d) is outside the clip or out of order", i, gait->contacts[i]);
            return SW_ERROR_INVALID_ARGUMENT;
        }
    int cycles = gait->contact_count - 1, nc = bvh->skeleton.channel_count;
    if (cycles == 1) return SW_OK;
    double *own = NULL;
    if (!weights) {
        own = malloc((size_t)nc * sizeof *own);
        if (!own || sw_leg_weights(&bvh->skeleton, gait->right_foot, gait->left_foot, own) != SW_OK) {
            sw_result r = own ? SW_ERROR_INVALID_ARGUMENT : SW_ERROR_OUT_OF_MEMORY;
            free(own);
            sw__error_set(err, r, "", 0, 0, "could not make the leg weights of the gait's feet");
            return r;
        }
        weights = own;
    }
    /* only the weighted channels are resampled: cycles x channels x SW_CYCLE_RESAMPLE */
    int used = 0;
    for (int c = 0; c < nc; c++) used += weights[c] != 0.0;
    size_t per = (size_t)used * SW_CYCLE_RESAMPLE;
    double *rs = malloc(((size_t)cycles * per + (size_t)cycles) * sizeof *rs + 1);
    if (!rs) {
        free(own);
        sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, "", 0, 0, "out of memory");
        return SW_ERROR_OUT_OF_MEMORY;
    }
    double *sum = rs + (size_t)cycles * per;
    for (int i = 0; i < cycles; i++) {
        size_t k = 0;
        for (int c = 0; c < nc; c++) {
            if (weights[c] == 0.0) continue;
            for (int m = 0; m < SW_CYCLE_RESAMPLE; m++)
                rs[(size_t)i * per + k++] = sample_at(bvh, gait->contacts[i], gait->contacts[i + 1], c,
                                                      (double)m / (SW_CYCLE_RESAMPLE - 1));
        }
        sum[i] = 0.0;
    }
    for (int i = 0; i < cycles; i++)
        for (int j = i + 1; j < cycles; j++) {
            double d = 0.0;
            size_t k = 0;
            for (int c = 0; c < nc; c++) {
                if (weights[c] == 0.0) continue;
                for (int m = 0; m < SW_CYCLE_RESAMPLE; m++, k++) {
                    double e = sw__angle_wrap(rs[(size_t)i * per + k] - rs[(size_t)j * per + k]);
                    d += weights[c] * e * e;
                }
            }
            sum[i] += d;
            sum[j] += d;
        }
    int best = 0;
    for (int i = 1; i < cycles; i++)
        if (sum[i] < sum[best]) best = i;
    *out_cycle = best;
    free(rs);
    free(own);
    return SW_OK;
}
