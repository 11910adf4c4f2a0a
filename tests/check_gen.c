/* The built-in walk generator: the standard character, determinism, feet on the belt, the
 * true contacts, the slope trend (uphill and downhill), individuality, the set writer and
 * desc validation. Geometry is checked through the real forward kinematics (sw_fk_frame),
 * never through the generator's own internals. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cglm/cglm.h>

#include "test_util.h"
#include "gen/gen_internal.h"

Suite *sw_gen_suite(void);

#define PI 3.14159265358979323846

/* ------------------------------------------------------------------------------------------
 * Helpers
 * ---------------------------------------------------------------------------------------- */

/* The channel of a joint's rotation about `axis` (0 X, 1 Y, 2 Z). */
static int rot_channel(const sw_skeleton *s, const char *joint, int axis) {
    int j = sw_skeleton_find_joint(s, joint);
    ck_assert_int_ge(j, 0);
    for (int c = 0; c < s->joints[j].channel_count; c++)
        if (s->joints[j].channels[c] == (sw_channel_type)(SW_CHANNEL_XROTATION + axis))
            return s->joints[j].first_channel + c;
    ck_abort_msg("joint %s has no rotation channel %d", joint, axis);
    return -1;
}

static sw_bvh walk_of(const sw_gen_desc *desc, int person, double slope, sw_gen_contacts *c) {
    sw_bvh bvh;
    sw_result r = sw_gen_walk(desc, person, slope, &bvh, c);
    ck_assert_msg(r == SW_OK, "sw_gen_walk(person %d, slope %g): %s", person, slope, sw_result_string(r));
    return bvh;
}

static double pearson(const double *x, const double *y, int n) {
    double mx = 0, my = 0, sxy = 0, sxx = 0, syy = 0;
    for (int i = 0; i < n; i++) mx += x[i], my += y[i];
    mx /= n, my /= n;
    for (int i = 0; i < n; i++) {
        sxy += (x[i] - mx) * (y[i] - my);
        sxx += (x[i] - mx) * (x[i] - mx);
        syy += (y[i] - my) * (y[i] - my);
    }
    return sxy / sqrt(sxx * syy);
}

/* Least-squares slope of y against x. */
static double fit_slope(const double *x, const double *y, int n) {
    double mx = 0, my = 0, sxy = 0, sxx = 0;
    for (int i = 0; i < n; i++) mx += x[i], my += y[i];
    mx /= n, my /= n;
    for (int i = 0; i < n; i++) sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
    return sxy / sxx;
}

/* Height above the belt y = z tan(slope), measured along the belt's normal. */
static double belt_height(const float p[3], double slope_deg) {
    double a = slope_deg * PI / 180.0;
    return (double)p[1] * cos(a) - (double)p[2] * sin(a);
}

/* The three sole points of a foot (docs/generator.md): heel 7 cm below and 5 cm behind the
 * ankle in the Foot frame; ball 2 cm below the Toe joint and the toe tip (its End Site),
 * in the Toe frame. */
static void sole_points(const sw_joint_world *w, int foot, int toe, float out[3][3]) {
    vec3 heel = {0.0f, -7.0f, -5.0f}, ball = {0.0f, -2.0f, 0.0f};
    sw_joint_world wf = w[foot], wt = w[toe]; /* copies: cglm takes no const */
    /* cglm wants its versors 16-byte aligned; the placements are plain floats */
    versor rf = {wf.rotation[0], wf.rotation[1], wf.rotation[2], wf.rotation[3]};
    versor rt = {wt.rotation[0], wt.rotation[1], wt.rotation[2], wt.rotation[3]};
    glm_quat_rotatev(rf, heel, out[0]);
    glm_vec3_add(out[0], wf.position, out[0]);
    glm_quat_rotatev(rt, ball, out[1]);
    glm_vec3_add(out[1], wt.position, out[1]);
    glm_vec3_copy(wt.end_site, out[2]);
}

/* Lowest sole point's height above the belt for one foot. */
static double sole_low(const sw_joint_world *w, int foot, int toe, double slope) {
    float pts[3][3];
    sole_points(w, foot, toe, pts);
    double lo = 1e30;
    for (int k = 0; k < 3; k++) {
        double h = belt_height(pts[k], slope);
        if (h < lo) lo = h;
    }
    return lo;
}

/* Figures of one walk, from the channels and the forward kinematics. */
typedef struct walk_figures {
    double knee_hs;   /* right knee flexion at the true contacts, mean, deg */
    double hip_hs;    /* right hip flexion (-RightUpLeg X) at the contacts, mean, deg */
    double trunk;     /* forward lean of the Spine->Neck line from vertical, mean over frames, deg (the
                       * pelvis below it takes the tilt the contact geometry asks for) */
    double cycle_s;   /* mean contact spacing, s */
    double clearance; /* lowest sole point of the right foot above the belt at 80 % of the
                       * cycle (mid-swing: stance ends by 69 % at any slope), mean, cm */
} walk_figures;

static walk_figures figures(const sw_gen_desc *desc, int person, double slope) {
    sw_gen_contacts c;
    sw_bvh b = walk_of(desc, person, slope, &c);
    const sw_skeleton *s = &b.skeleton;
    int knee = rot_channel(s, "RightLeg", 0), hip = rot_channel(s, "RightUpLeg", 0);
    int neck = sw_skeleton_find_joint(s, "Neck"), spine = sw_skeleton_find_joint(s, "Spine"),
        foot = sw_skeleton_find_joint(s, "RightFoot"), toe = sw_skeleton_find_joint(s, "RightToe");
    ck_assert_int_ge(c.count, 3);
    walk_figures f = {0, 0, 0, 0, 0};
    for (int i = 0; i < c.count; i++) {
        f.knee_hs += b.values[(size_t)c.frames[i] * 66 + (size_t)knee] / c.count;
        f.hip_hs += -b.values[(size_t)c.frames[i] * 66 + (size_t)hip] / c.count;
    }
    f.cycle_s = (c.frames[c.count - 1] - c.frames[0]) * b.frame_time / (c.count - 1);
    sw_joint_world *w = malloc((size_t)s->joint_count * sizeof *w);
    ck_assert_ptr_nonnull(w);
    double *low = malloc((size_t)b.frame_count * sizeof *low);
    ck_assert_ptr_nonnull(low);
    for (int fr = 0; fr < b.frame_count; fr++) {
        ck_assert_int_eq(sw_fk_frame(s, b.values + (size_t)fr * 66, w), SW_OK);
        double dz = (double)(w[neck].position[2] - w[spine].position[2]);
        double dy = (double)(w[neck].position[1] - w[spine].position[1]);
        f.trunk += atan2(dz, dy) * 180.0 / PI / b.frame_count;
        low[fr] = sole_low(w, foot, toe, slope);
    }
    for (int i = 0; i + 1 < c.count; i++) {
        int fr = c.frames[i] + (int)(0.8 * (c.frames[i + 1] - c.frames[i]) + 0.5);
        f.clearance += low[fr] / (c.count - 1);
    }
    free(low);
    free(w);
    sw_bvh_free(&b);
    sw_gen_contacts_free(&c);
    return f;
}

/* ------------------------------------------------------------------------------------------
 * The standard character
 * ---------------------------------------------------------------------------------------- */

START_TEST(test_skeleton) {
    static const struct {
        const char *name, *parent;
        int end;
    } want[] = {
        {"Hips", NULL, 0},           {"Spine", "Hips", 0},          {"Chest", "Spine", 0},
        {"Neck", "Chest", 0},        {"Head", "Neck", 1},           {"LeftShoulder", "Chest", 0},
        {"LeftArm", "LeftShoulder", 0}, {"LeftForeArm", "LeftArm", 0}, {"LeftHand", "LeftForeArm", 1},
        {"RightShoulder", "Chest", 0}, {"RightArm", "RightShoulder", 0},
        {"RightForeArm", "RightArm", 0}, {"RightHand", "RightForeArm", 1},
        {"LeftUpLeg", "Hips", 0},    {"LeftLeg", "LeftUpLeg", 0},   {"LeftFoot", "LeftLeg", 0},
        {"LeftToe", "LeftFoot", 1},  {"RightUpLeg", "Hips", 0},     {"RightLeg", "RightUpLeg", 0},
        {"RightFoot", "RightLeg", 0}, {"RightToe", "RightFoot", 1},
    };
    sw_skeleton s;
    ck_assert_int_eq(sw_gen_standard_skeleton(&s), SW_OK);
    ck_assert_int_eq(s.joint_count, 21);
    ck_assert_int_eq(s.channel_count, 66);
    for (int i = 0; i < 21; i++) {
        int j = sw_skeleton_find_joint(&s, want[i].name);
        ck_assert_msg(j >= 0, "no joint %s", want[i].name);
        int p = want[i].parent ? sw_skeleton_find_joint(&s, want[i].parent) : -1;
        ck_assert_int_eq(s.joints[j].parent, p);
        ck_assert_int_eq(s.joints[j].has_end_site, want[i].end);
        sw_rotation_order order;
        ck_assert(sw_joint_rotation_order(&s.joints[j], &order));
        ck_assert_int_eq(order, SW_ORDER_ZXY);
        ck_assert_int_eq(s.joints[j].channel_count, j == 0 ? 6 : 3);
    }
    static const sw_channel_type root[6] = {SW_CHANNEL_XPOSITION, SW_CHANNEL_YPOSITION, SW_CHANNEL_ZPOSITION,
                                            SW_CHANNEL_ZROTATION, SW_CHANNEL_XROTATION, SW_CHANNEL_YROTATION};
    for (int c = 0; c < 6; c++) ck_assert_int_eq(s.joints[0].channels[c], root[c]);

    /* standing pose: the root at 96 cm puts the soles on the floor (hip joints at 92 cm, in
     * the 90-95 cm adult range) and the hands below the hips, beside the body */
    double frame[66] = {0};
    frame[1] = 96.0;
    sw_joint_world w[21];
    ck_assert_int_eq(sw_fk_frame(&s, frame, w), SW_OK);
    int lul = sw_skeleton_find_joint(&s, "LeftUpLeg"), rf = sw_skeleton_find_joint(&s, "RightFoot"),
        rt = sw_skeleton_find_joint(&s, "RightToe"), lh = sw_skeleton_find_joint(&s, "LeftHand"),
        head = sw_skeleton_find_joint(&s, "Head");
    ck_assert_double_eq_tol(w[lul].position[1], 92.0, 1e-4);
    ck_assert_double_eq_tol(sole_low(w, rf, rt, 0.0), 0.0, 1e-4);
    ck_assert_double_gt(w[lh].position[0], 15.0);
    ck_assert_double_lt(w[lh].position[1], 96.0);
    ck_assert_double_gt(w[head].end_site[1], 165.0);
    ck_assert_double_lt(w[head].end_site[1], 185.0);
    sw_skeleton_free(&s);
}
END_TEST

/* The sign conventions docs/generator.md states, through the real FK. */
START_TEST(test_fk_signs) {
    sw_skeleton s;
    ck_assert_int_eq(sw_gen_standard_skeleton(&s), SW_OK);
    double frame[66] = {0};
    frame[1] = 96.0;
    sw_joint_world w0[21], w1[21];
    ck_assert_int_eq(sw_fk_frame(&s, frame, w0), SW_OK);
    int knee = sw_skeleton_find_joint(&s, "RightLeg"), ankle = sw_skeleton_find_joint(&s, "RightFoot");
    int toe = sw_skeleton_find_joint(&s, "RightToe"), neck = sw_skeleton_find_joint(&s, "Neck");
    frame[rot_channel(&s, "RightUpLeg", 0)] = -30.0; /* hip flexion: the knee goes forward */
    frame[rot_channel(&s, "RightLeg", 0)] = 40.0;    /* knee flexion: the shin goes back */
    frame[rot_channel(&s, "RightFoot", 0)] = 20.0;   /* plantarflexion: the toes go down */
    frame[rot_channel(&s, "Spine", 0)] = 10.0;       /* forward lean */
    ck_assert_int_eq(sw_fk_frame(&s, frame, w1), SW_OK);
    ck_assert_double_gt(w1[knee].position[2], 20.0);                         /* 43 sin 30 = 21.5 */
    ck_assert_double_lt(w1[ankle].position[2], (double)w1[knee].position[2] - 2.0); /* shin at -10 deg */
    ck_assert_double_lt(w1[toe].position[1] - w1[ankle].position[1], w0[toe].position[1] - w0[ankle].position[1]);
    ck_assert_double_gt(w1[neck].position[2], 5.0);
    sw_skeleton_free(&s);
}
END_TEST

/* ------------------------------------------------------------------------------------------
 * Determinism
 * ---------------------------------------------------------------------------------------- */

START_TEST(test_deterministic) {
    sw_gen_desc d = {0};
    d.seed = 42;
    d.duration_s = 4.0;
    sw_gen_contacts c1, c2;
    sw_bvh a = walk_of(&d, 2, 7.5, &c1), b = walk_of(&d, 2, 7.5, &c2);
    ck_assert_int_eq(a.frame_count, 480);
    ck_assert_double_eq(a.frame_time, 1.0 / 120.0);
    ck_assert(memcmp(a.values, b.values, (size_t)a.frame_count * 66 * sizeof(double)) == 0);
    ck_assert_int_eq(c1.count, c2.count);
    ck_assert(memcmp(c1.frames, c2.frames, (size_t)c1.count * sizeof(int)) == 0);
    sw_bvh_free(&b);
    sw_gen_contacts_free(&c2);
    /* another seed: another person (cycle timing and angles differ) */
    d.seed = 43;
    b = walk_of(&d, 2, 7.5, &c2);
    double diff = 0.0;
    for (size_t i = 0; i < (size_t)a.frame_count * 66; i++) diff += fabs(a.values[i] - b.values[i]);
    ck_assert_double_gt(diff / ((double)a.frame_count * 66), 0.5); /* deg (or cm) per value */
    sw_bvh_free(&a);
    sw_bvh_free(&b);
    sw_gen_contacts_free(&c1);
    sw_gen_contacts_free(&c2);
    /* the zero desc is the default desc */
    sw_gen_desc z = {0}, def = {1, 6, 0, NULL, 20.0, 120.0, 0, 0};
    a = walk_of(&z, 0, 0.0, NULL);
    b = walk_of(&def, 0, 0.0, NULL);
    ck_assert_int_eq(a.frame_count, 2400);
    ck_assert(memcmp(a.values, b.values, (size_t)a.frame_count * 66 * sizeof(double)) == 0);
    sw_bvh_free(&a);
    sw_bvh_free(&b);
}
END_TEST

/* ------------------------------------------------------------------------------------------
 * Feet on the belt
 * ---------------------------------------------------------------------------------------- */

/* Frames f0..f1 of a walk's world poses w (21 joints a frame), where one foot carries the body
 * alone: its lowest sole point moves backward along the belt (over 0.3 m/s) at one steady
 * speed (within 2 % and 0.5 cm/s), the frames where the other foot's dip lifts it aside. */
static void assert_rides_the_belt(const sw_joint_world *w, int f0, int f1, int foot, int toe, double slope,
                                  double frame_time) {
    const double a = slope * PI / 180.0;
    double v0 = 0.0;
    int nv = 0;
    for (int f = f0; f < f1; f++) {
        if (sole_low(w + (size_t)f * 21, foot, toe, slope) > 0.01 || sole_low(w + (size_t)(f + 1) * 21, foot, toe, slope) > 0.01)
            continue; /* lifted by the other foot's dip: not riding the belt */
        float h0[3][3], h1[3][3];
        sole_points(w + (size_t)f * 21, foot, toe, h0);
        sole_points(w + (size_t)(f + 1) * 21, foot, toe, h1);
        int k = 0; /* the point on the belt at the step's end: the foot rolls over heel and ball */
        for (int q = 1; q < 3; q++)
            if (belt_height(h1[q], slope) < belt_height(h1[k], slope)) k = q;
        double along = ((double)(h1[k][1] - h0[k][1]) * sin(a) + (double)(h1[k][2] - h0[k][2]) * cos(a)) / frame_time;
        if (nv++ == 0) v0 = along;
        ck_assert_double_lt(along, -30.0);                            /* backward, > 0.3 m/s */
        ck_assert_double_lt(fabs(along - v0), 0.02 * fabs(v0) + 0.5); /* steady */
    }
}

/*
 * Every person, uphill, level and downhill to the range ends (docs/generator.md, "Walks from
 * sagittal curves"). The root is placed so that the lowest sole point of either foot lies on
 * the belt: no sole point is ever below it (0.01 cm: single-precision forward kinematics), and
 * in every frame some sole point touches it (within 0.01 cm). In single support (15-45 % of a
 * foot's own cycle) the foot on the ground is on the belt within 0.5 cm in most frames: real
 * curves on another body's proportions let the swinging foot pass a little below the
 * supporting one now and then, and the supporting foot then lifts (measured with seed 7: at
 * least 84 % of the frames in every walk, the worst far past the data's slopes; at most
 * 3.6 cm); the test holds 80 % and 4 cm. While the right foot carries the body
 * alone (20-40 %) it rides the belt backward at one steady speed within each cycle (the belt
 * carries each cycle's own travel).
 */
START_TEST(test_belt_contact) {
    static const double slopes[] = {-30, -20, -10, -5, 0, 5, 10, 15, 20, 30};
    sw_gen_desc d = {0};
    d.seed = 7;
    d.duration_s = 8.0;
    double worst_below = 0.0, worst_low = 0.0, worst_float = 0.0, worst_share = 1.0;
    for (int p = 0; p < 6; p++) {
        for (size_t si = 0; si < sizeof slopes / sizeof slopes[0]; si++) {
            double slope = slopes[si];
            sw_gen_contacts c;
            sw_bvh b = walk_of(&d, p, slope, &c);
            const sw_skeleton *s = &b.skeleton;
            int feet[2] = {sw_skeleton_find_joint(s, "LeftFoot"), sw_skeleton_find_joint(s, "RightFoot")};
            int toes[2] = {sw_skeleton_find_joint(s, "LeftToe"), sw_skeleton_find_joint(s, "RightToe")};
            sw_joint_world *w = malloc((size_t)b.frame_count * 21 * sizeof *w);
            ck_assert_ptr_nonnull(w);
            for (int f = 0; f < b.frame_count; f++) {
                ck_assert_int_eq(sw_fk_frame(s, b.values + (size_t)f * 66, w + (size_t)f * 21), SW_OK);
                double low = 1e30;
                for (int side = 0; side < 2; side++) {
                    float pts[3][3];
                    sole_points(w + (size_t)f * 21, feet[side], toes[side], pts);
                    for (int k = 0; k < 3; k++) {
                        double h = belt_height(pts[k], slope);
                        if (-h > worst_below) worst_below = -h;
                        if (h < low) low = h;
                        ck_assert_msg(h > -0.01, "person %d slope %g frame %d: sole point %d %.3f cm below the belt",
                                      p, slope, f, k, -h);
                    }
                }
                if (fabs(low) > worst_low) worst_low = fabs(low);
                ck_assert_msg(fabs(low) < 0.01, "person %d slope %g frame %d: the lowest sole point %.3f cm off the belt",
                              p, slope, f, low);
            }
            int on = 0, frames = 0;
            for (int i = 0; i + 1 < c.count; i++) {
                int c0 = c.frames[i], n = c.frames[i + 1] - c0;
                for (int side = 0; side < 2; side++) { /* the left foot's cycle starts half a cycle later */
                    int from = c0 + (int)ceil((side ? 0.15 : 0.65) * n), to = c0 + (int)((side ? 0.45 : 0.95) * n);
                    for (int f = from; f <= to && f < b.frame_count; f++) {
                        double h = sole_low(w + (size_t)f * 21, feet[side], toes[side], slope);
                        if (h > worst_float) worst_float = h;
                        on += h < 0.5;
                        frames++;
                        ck_assert_msg(h < 4.0, "person %d slope %g frame %d side %d: supporting foot %.2f cm above the belt",
                                      p, slope, f, side, h);
                    }
                }
                /* the right foot alone on the belt */
                assert_rides_the_belt(w, c0 + (int)ceil(0.20 * n), c0 + (int)(0.40 * n), feet[1], toes[1], slope,
                                      b.frame_time);
            }
            double share = frames ? (double)on / frames : 1.0;
            if (share < worst_share) worst_share = share;
            ck_assert_msg(share >= 0.80, "person %d slope %g: the supporting foot on the belt in %.0f %% of single support",
                          p, slope, 100.0 * share);
            free(w);
            sw_bvh_free(&b);
            sw_gen_contacts_free(&c);
        }
    }
    fprintf(stderr, "gen: lowest sole point off the belt at most %.4f cm, below it at most %.4f cm; supporting foot "
                    "on the belt in >= %.0f %% of single support, at most %.2f cm above it\n",
            worst_low, worst_below, 100.0 * worst_share, worst_float);
}
END_TEST

/* ------------------------------------------------------------------------------------------
 * The true contacts
 * ---------------------------------------------------------------------------------------- */

/* The median interval between consecutive contacts, in frames; every interval within 10 % of
 * it and the contacts increasing. */
static double median_contact_interval(const sw_gen_contacts *c) {
    int iv[64] = {0}, n = 0;
    for (int i = 0; i + 1 < c->count && n < 64; i++) {
        ck_assert_int_gt(c->frames[i + 1], c->frames[i]);
        iv[n++] = c->frames[i + 1] - c->frames[i];
    }
    for (int i = 1; i < n; i++)
        for (int j = i; j > 0 && iv[j] < iv[j - 1]; j--) {
            int t = iv[j];
            iv[j] = iv[j - 1];
            iv[j - 1] = t;
        }
    double median = iv[n / 2];
    for (int i = 0; i < n; i++) ck_assert_double_lt(fabs(iv[i] - median), 0.10 * median);
    return median;
}

/* The period of channel `knee`, in frames: its autocorrelation's peak between 0.6 s and 1.5
 * contact spacings (the peaks at whole multiples of the period are as high as the first, the
 * cycles' own offsets varying at random). */
static int knee_period(const sw_bvh *b, int knee, double median) {
    double mean = 0.0;
    for (int f = 0; f < b->frame_count; f++) mean += b->values[(size_t)f * 66 + (size_t)knee] / b->frame_count;
    int best = 0;
    double best_r = -1e30;
    for (int lag = (int)(0.6 / b->frame_time); lag <= (int)(1.5 * median); lag++) {
        double r = 0.0;
        for (int f = 0; f + lag < b->frame_count; f++)
            r += (b->values[(size_t)f * 66 + (size_t)knee] - mean) * (b->values[(size_t)(f + lag) * 66 + (size_t)knee] - mean);
        r /= (b->frame_count - lag);
        if (r > best_r) best_r = r, best = lag;
    }
    return best;
}

/*
 * Spacing: the median contact interval agrees within 3 % with the period of the right knee
 * angle found independently (autocorrelation peak between 0.6 s and 1.5 intervals); every interval is
 * within 10 % of the median (cycle-to-cycle variation is at most 3 sd of <= 1.8 %).
 * Position: a contact is the curves' heel strike (phase 0), where the data put it, and the
 * walk builder keeps the leading heel and the trailing foot on the surface there; so at each
 * contact the right foot is down (its lowest sole point within 2.5 cm of the belt, measured at
 * most 1.8: the other foot may hold the body a little higher, see test_belt_contact), it came
 * from a swing (the heel rose over 10 cm between 55 % and 95 % of the cycle before, measured
 * at least 16.6: real heels rise 25-30 cm after toe-off, while the toes pass the ground at
 * mid-swing with 1-2 cm to spare, here sometimes less), it is down 8 % after (< 4 cm,
 * measured at most 2.6), and the ankle moves slower at the contact than at any point of the
 * preceding swing by far.
 */
START_TEST(test_contacts) {
    static const double slopes[] = {-10, 0, 15};
    double worst_at = 0.0, worst_after = 0.0, worst_top = 1e9;
    sw_gen_desc d = {0};
    d.seed = 11;
    d.duration_s = 12.0;
    for (int p = 0; p < 6; p++)
        for (int si = 0; si < 3; si++) {
            double slope = slopes[si];
            sw_gen_contacts c;
            sw_bvh b = walk_of(&d, p, slope, &c);
            const sw_skeleton *s = &b.skeleton;
            int knee = rot_channel(s, "RightLeg", 0);
            int foot = sw_skeleton_find_joint(s, "RightFoot"), toe = sw_skeleton_find_joint(s, "RightToe");
            ck_assert_int_ge(c.count, 8);
            double median = median_contact_interval(&c);
            int best = knee_period(&b, knee, median);
            ck_assert_msg(fabs(best - median) < 0.03 * median, "person %d slope %g: knee period %d frames, contacts %g",
                          p, slope, best, median);
            /* heel position around each contact */
            sw_joint_world w[21];
            int after = (int)(0.08 * median);
            for (int i = 1; i + 1 < c.count; i++) {
                int f = c.frames[i];
                ck_assert_int_eq(sw_fk_frame(s, b.values + (size_t)f * 66, w), SW_OK);
                double at_contact = sole_low(w, foot, toe, slope);
                if (at_contact > worst_at) worst_at = at_contact;
                ck_assert_msg(at_contact < 2.5, "person %d slope %g contact %d: foot %.2f cm up", p, slope, f, at_contact);
                double top = 0.0; /* the swing that ends here: how high the heel rose */
                for (int g = c.frames[i - 1] + (int)(0.55 * median); g < f - (int)(0.05 * median); g++) {
                    float pts[3][3];
                    ck_assert_int_eq(sw_fk_frame(s, b.values + (size_t)g * 66, w), SW_OK);
                    sole_points(w, foot, toe, pts);
                    top = fmax(top, belt_height(pts[0], slope));
                }
                if (top < worst_top) worst_top = top;
                ck_assert_msg(top > 10.0, "person %d slope %g contact %d: the heel rose %.2f cm in the swing", p, slope,
                              f, top);
                ck_assert_int_eq(sw_fk_frame(s, b.values + (size_t)(f + after) * 66, w), SW_OK);
                double down = sole_low(w, foot, toe, slope);
                if (down > worst_after) worst_after = down;
                ck_assert_msg(down < 4.0, "person %d slope %g contact %d: foot %.2f cm up 8 %% later", p, slope, f, down);
                /* speed of the ankle: at the contact frame below the swing's peak by far */
                double peak = 0.0, at = 0.0;
                for (int g = c.frames[i - 1] + (int)(0.7 * median); g < f + 1; g++) {
                    sw_joint_world a0[21], a1[21];
                    ck_assert_int_eq(sw_fk_frame(s, b.values + (size_t)g * 66, a0), SW_OK);
                    ck_assert_int_eq(sw_fk_frame(s, b.values + (size_t)(g + 1) * 66, a1), SW_OK);
                    vec3 dv;
                    glm_vec3_sub(a1[foot].position, a0[foot].position, dv);
                    double v = (double)glm_vec3_norm(dv) / b.frame_time;
                    if (v > peak) peak = v;
                    if (g == f) at = v;
                }
                ck_assert_double_lt(at, 0.6 * peak);
            }
            sw_bvh_free(&b);
            sw_gen_contacts_free(&c);
        }
    fprintf(stderr, "gen: right foot at most %.2f cm above the belt at its contacts, %.2f cm 8 %% of a cycle later; "
                    "its heel rises at least %.1f cm in every swing\n",
            worst_at, worst_after, worst_top);
}
END_TEST

/* ------------------------------------------------------------------------------------------
 * The slope trend
 * ---------------------------------------------------------------------------------------- */

/*
 * Uphill 0..20 deg, averaged over the 6 people (whose legs average to the calibrated
 * population's, gen_walk.c): the trend of real ramp walking (Camargo et al. 2021, pooled over
 * 15 people at a mean 10.6 deg: knee flexion at heel strike 7.7 deg level, 31.5 incline;
 * hip flexion 22.6 and 45.7; so about +2.2 deg per degree each). At level the knee and the hip
 * at contact lie within 1.5 deg of the real 7.7 and 22.6 (the model's 6 harmonics and the
 * contact frame's rounding move them by less than 1); per degree 1.9-2.6 for both (the real
 * +2.2, linear through 20 deg in the model; the pooled ramps' per-degree figure is itself an
 * estimate); strictly increasing with r > 0.9; the cycle longer on every steeper slope; the
 * trunk leaning further forward (0.2-0.7 deg per degree: the body style's 0.35-0.65 on the
 * chest, less the pelvis tilt the contact geometry asks for) and the swing clearance
 * growing (r > 0.9).
 */
START_TEST(test_slope_trend) {
    static const double slopes[] = {0, 5, 10, 15, 20};
    double knee[5] = {0}, hip[5] = {0}, trunk[5] = {0}, cycle[5] = {0}, lift[5] = {0};
    sw_gen_desc d = {0};
    d.seed = 2024;
    d.duration_s = 12.0;
    for (int si = 0; si < 5; si++)
        for (int p = 0; p < 6; p++) {
            walk_figures f = figures(&d, p, slopes[si]);
            knee[si] += f.knee_hs / 6, hip[si] += f.hip_hs / 6, trunk[si] += f.trunk / 6;
            cycle[si] += f.cycle_s / 6, lift[si] += f.clearance / 6;
        }
    for (int si = 0; si < 5; si++)
        fprintf(stderr, "gen: slope %4.0f: knee@contact %5.1f  hip@contact %5.1f  trunk %5.1f  cycle %.3f s  mid-swing clearance %.1f cm\n",
                slopes[si], knee[si], hip[si], trunk[si], cycle[si], lift[si]);
    double bh = fit_slope(slopes, hip, 5), bt = fit_slope(slopes, trunk, 5), bk = fit_slope(slopes, knee, 5);
    fprintf(stderr, "gen: per degree of slope: knee %.2f, hip %.2f, trunk %.2f deg/deg; r knee %.3f hip %.3f trunk %.3f cycle %.3f\n",
            bk, bh, bt, pearson(slopes, knee, 5), pearson(slopes, hip, 5), pearson(slopes, trunk, 5),
            pearson(slopes, cycle, 5));
    for (int si = 1; si < 5; si++) {
        ck_assert_double_gt(knee[si], knee[si - 1]);
        ck_assert_double_gt(cycle[si], cycle[si - 1]);
    }
    ck_assert_double_gt(pearson(slopes, knee, 5), 0.9);
    ck_assert_double_gt(pearson(slopes, hip, 5), 0.9);
    ck_assert_double_gt(pearson(slopes, trunk, 5), 0.9);
    ck_assert_double_gt(pearson(slopes, cycle, 5), 0.9);
    ck_assert_double_gt(pearson(slopes, lift, 5), 0.9);
    ck_assert_double_lt(fabs(knee[0] - 7.7), 1.5);
    ck_assert_double_lt(fabs(hip[0] - 22.6), 1.5);
    ck_assert_double_ge(bh, 1.9);
    ck_assert_double_le(bh, 2.6);
    ck_assert_double_ge(bk, 1.9);
    ck_assert_double_le(bk, 2.6);
    ck_assert_double_ge(bt, 0.2);
    ck_assert_double_le(bt, 0.7);
}
END_TEST

/*
 * Downhill is not uphill mirrored (real decline at 10.6 deg: knee at heel strike 14.2 against
 * 7.7 level, hip 18.3 against 22.6): at -10 deg the knee is more flexed at contact than on the
 * level (as it is at +10), while the hip, which flexes much more at +10 (> 8 deg more), does
 * not flex more at -10 (< 3 deg more), and the trunk does not lean further forward.
 */
START_TEST(test_downhill) {
    double knee[3] = {0}, hip[3] = {0}, trunk[3] = {0};
    static const double slopes[3] = {-10, 0, 10};
    sw_gen_desc d = {0};
    d.seed = 99;
    d.duration_s = 10.0;
    for (int si = 0; si < 3; si++)
        for (int p = 0; p < 6; p++) {
            walk_figures f = figures(&d, p, slopes[si]);
            knee[si] += f.knee_hs / 6, hip[si] += f.hip_hs / 6, trunk[si] += f.trunk / 6;
        }
    fprintf(stderr, "gen: -10/0/+10: knee@contact %.1f %.1f %.1f, hip@contact %.1f %.1f %.1f, trunk %.1f %.1f %.1f\n",
            knee[0], knee[1], knee[2], hip[0], hip[1], hip[2], trunk[0], trunk[1], trunk[2]);
    ck_assert_double_gt(knee[0], knee[1] + 2.0);
    ck_assert_double_gt(knee[2], knee[1] + 2.0);
    ck_assert_double_gt(hip[2], hip[1] + 8.0);
    ck_assert_double_lt(hip[0], hip[1] + 3.0);
    ck_assert_double_le(trunk[0], trunk[1]);
}
END_TEST

/* ------------------------------------------------------------------------------------------
 * Individuality
 * ---------------------------------------------------------------------------------------- */

/*
 * People differ: their level cycle durations spread over more than 0.06 s (the draw has the
 * real between-person SD, 0.046 s, clipped at two SDs; six people spread over 0.18 s here). And individuality dominates: over the 66 channels' per-walk
 * means (the posture), the variance between people (at a fixed slope, averaged over
 * slopes) exceeds the variance between slopes (for a fixed person, averaged over people).
 */
START_TEST(test_people_differ) {
    static const double slopes[] = {0, 5, 10, 15, 20};
    enum { P = 6, S = 5 };
    static double mean[P][S][66];
    double cyc[P];
    sw_gen_desc d = {0};
    d.seed = 5;
    d.duration_s = 6.0;
    for (int p = 0; p < P; p++)
        for (int s = 0; s < S; s++) {
            sw_gen_contacts c;
            sw_bvh b = walk_of(&d, p, slopes[s], &c);
            for (int ch = 0; ch < 66; ch++) {
                double m = 0.0;
                for (int f = 0; f < b.frame_count; f++) m += b.values[(size_t)f * 66 + (size_t)ch];
                mean[p][s][ch] = m / b.frame_count;
            }
            if (s == 0) cyc[p] = (c.frames[c.count - 1] - c.frames[0]) * b.frame_time / (c.count - 1);
            sw_bvh_free(&b);
            sw_gen_contacts_free(&c);
        }
    double lo = 1e9, hi = -1e9;
    for (int p = 0; p < P; p++) lo = cyc[p] < lo ? cyc[p] : lo, hi = cyc[p] > hi ? cyc[p] : hi;
    ck_assert_double_gt(hi - lo, 0.06);
    double between_people = 0.0, between_slopes = 0.0;
    for (int ch = 3; ch < 66; ch++) { /* rotations only: the root's position is cm, not deg */
        for (int s = 0; s < S; s++) {
            double m = 0.0, v = 0.0;
            for (int p = 0; p < P; p++) m += mean[p][s][ch] / P;
            for (int p = 0; p < P; p++) v += (mean[p][s][ch] - m) * (mean[p][s][ch] - m) / P;
            between_people += v / S;
        }
        for (int p = 0; p < P; p++) {
            double m = 0.0, v = 0.0;
            for (int s = 0; s < S; s++) m += mean[p][s][ch] / S;
            for (int s = 0; s < S; s++) v += (mean[p][s][ch] - m) * (mean[p][s][ch] - m) / S;
            between_slopes += v / P;
        }
    }
    fprintf(stderr, "gen: level cycle durations spread %.3f s; posture variance between people %.0f, between slopes %.0f deg^2\n",
            hi - lo, between_people, between_slopes);
    ck_assert_double_gt(between_people, between_slopes);
}
END_TEST

/* ------------------------------------------------------------------------------------------
 * The set writer
 * ---------------------------------------------------------------------------------------- */

static char *slurp(const char *path) {
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *buf = malloc((size_t)n + 1);
    if (buf && fread(buf, 1, (size_t)n, f) != (size_t)n) n = 0;
    if (buf) buf[n] = '\0';
    fclose(f);
    return buf;
}

/* The set written by test_write_set into sub: its manifest (a comment with the seed, the
 * header, the six rows) read by the project's manifest reader, and extra.tsv. */
static void check_set_manifests(const char *sub) {
    char path[1024];
    sw_error err;
    sw_result r;
    snprintf(path, sizeof path, "%s/manifest.tsv", sub);
    char *m = slurp(path);
    ck_assert_ptr_nonnull(m);
    ck_assert(m[0] == '#');
    ck_assert_ptr_nonnull(strstr(m, "seed 3"));
    ck_assert_ptr_nonnull(strstr(m, "\nsubject\tslope_deg\tpath\n"));
    ck_assert_ptr_nonnull(strstr(m, "\np1\t-5\tp1_-5.bvh\n"));
    ck_assert_ptr_nonnull(strstr(m, "\np2\t12.5\tp2_12.5.bvh\n"));
    int rows = 0;
    for (const char *q = m; *q; q++) rows += *q == '\n';
    ck_assert_int_eq(rows, 2 + 6);
    free(m);
    /* and the project's manifest reader takes it */
    sw_manifest man;
    r = sw_manifest_read(path, &man, &err);
    ck_assert_msg(r == SW_OK, "sw_manifest_read: %s", err.message);
    ck_assert_int_eq(man.row_count, 6);
    ck_assert_str_eq(man.parameter, "slope_deg");
    ck_assert_str_eq(man.rows[2].subject, "p1");
    ck_assert_double_eq(man.rows[2].value, 12.5);
    ck_assert_ptr_nonnull(strstr(man.rows[2].path, "/a/b/p1_12.5.bvh"));
    sw_manifest_free(&man);
    snprintf(path, sizeof path, "%s/extra.tsv", sub);
    m = slurp(path);
    ck_assert_ptr_nonnull(m);
    ck_assert_ptr_nonnull(strstr(m, "\nsubject\tslope_deg\tpath\nx1\t0\tx1_0.bvh\n"));
    free(m);

}

/* One walk of that set: it reads back with 66 channels and 120 frames, equals the generator's
 * walk to the digits written, and its .contacts file lists the walk's known contacts. */
static void check_set_walk(const char *sub, const sw_gen_desc *d, const char *file, int person, double slope) {
    char path[1024];
    sw_error err;
    sw_result r;
    snprintf(path, sizeof path, "%s/%s.bvh", sub, file);
    sw_bvh got;
    r = sw_bvh_read_file(path, NULL, &got, &err);
    ck_assert_msg(r == SW_OK, "%s: %s", path, err.message);
    sw_gen_contacts c;
    sw_bvh want = walk_of(d, person, slope, &c);
    ck_assert_int_eq(got.skeleton.channel_count, 66);
    ck_assert_int_eq(got.frame_count, 120);
    ck_assert_int_eq(got.frame_count, want.frame_count);
    ck_assert_double_eq_tol(got.frame_time, 1.0 / 60.0, 1e-12);
    for (size_t k = 0; k < (size_t)want.frame_count * 66; k++)
        ck_assert_double_eq_tol(got.values[k], want.values[k], 1e-7 * (fabs(want.values[k]) + 1.0));
    /* contacts beside the file */
    snprintf(path, sizeof path, "%s/%s.bvh.contacts", sub, file);
    char *text = slurp(path);
    ck_assert_ptr_nonnull(text);
    ck_assert(text[0] == '#');
    const char *q = strchr(text, '\n');
    for (int k = 0; k < c.count; k++) {
        ck_assert_ptr_nonnull(q);
        ck_assert_int_eq((int)strtol(q + 1, NULL, 10), c.frames[k]);
        q = strchr(q + 1, '\n');
    }
    ck_assert(q && q[1] == '\0');
    free(text);
    sw_bvh_free(&got);
    sw_bvh_free(&want);
    sw_gen_contacts_free(&c);
}

START_TEST(test_write_set) {
    char dir[256], sub[512], path[1024];
    ck_assert_ptr_nonnull(sw_test_temp_dir(dir, sizeof dir));
    snprintf(sub, sizeof sub, "%s/a/b", dir); /* created with its parents */
    static const double slopes[] = {-5, 0, 12.5};
    sw_gen_desc d = {0};
    d.seed = 3;
    d.people = 2;
    d.slope_count = 3;
    d.slopes_deg = slopes;
    d.duration_s = 2.0;
    d.fps = 60.0;
    d.extra_people = 1;
    d.write_contacts = 1;
    sw_error err;
    sw_result r = sw_gen_write_set(&d, sub, NULL, &err);
    ck_assert_msg(r == SW_OK, "sw_gen_write_set: %s", err.message);

    check_set_manifests(sub);

    /* every file reads back, 66 channels, and equals the walk to the digits written */
    static const char *const files[] = {"p1_-5", "p1_0", "p1_12.5", "p2_-5", "p2_0", "p2_12.5", "x1_0"};
    static const int person[] = {0, 0, 0, 1, 1, 1, 2};
    static const double slope[] = {-5, 0, 12.5, -5, 0, 12.5, 0};
    for (int i = 0; i < 7; i++) check_set_walk(sub, &d, files[i], person[i], slope[i]);

    /* the same desc writes the same bytes */
    char dir2[256];
    ck_assert_ptr_nonnull(sw_test_temp_dir(dir2, sizeof dir2));
    ck_assert_int_eq(sw_gen_write_set(&d, dir2, NULL, &err), SW_OK);
    for (int i = 0; i < 7; i++) {
        char p2[1024];
        snprintf(path, sizeof path, "%s/%s.bvh", sub, files[i]);
        snprintf(p2, sizeof p2, "%s/%s.bvh", dir2, files[i]);
        char *x = slurp(path), *y = slurp(p2);
        ck_assert_ptr_nonnull(x);
        ck_assert_ptr_nonnull(y);
        ck_assert_str_eq(x, y);
        free(x);
        free(y);
    }
    ck_assert_int_eq(sw_test_remove_dir(dir), 0);
    ck_assert_int_eq(sw_test_remove_dir(dir2), 0);
}
END_TEST

/* ------------------------------------------------------------------------------------------
 * Validation
 * ---------------------------------------------------------------------------------------- */

static const double nan_slopes[] = {0.0, NAN};
static const double steep[] = {0.0, 31.0};
static const double steep_down[] = {-30.5};
static const double twice[] = {5.0, 0.0, 5.0};
static const double ok_slopes[] = {0.0};

static const struct {
    sw_gen_desc desc;
    const char *field;
} bad_descs[] = {
    {{1, -1, 0, NULL, 0, 0, 0, 0}, "people"},
    {{1, 65, 0, NULL, 0, 0, 0, 0}, "people"},
    {{1, 0, -1, NULL, 0, 0, 0, 0}, "slope_count"},
    {{1, 0, 33, ok_slopes, 0, 0, 0, 0}, "slope_count"},
    {{1, 0, 2, NULL, 0, 0, 0, 0}, "slopes_deg"},
    {{1, 0, 2, nan_slopes, 0, 0, 0, 0}, "slopes_deg[1]"},
    {{1, 0, 2, steep, 0, 0, 0, 0}, "slopes_deg[1]"},
    {{1, 0, 1, steep_down, 0, 0, 0, 0}, "slopes_deg[0]"},
    {{1, 0, 3, twice, 0, 0, 0, 0}, "slopes_deg[2]"},
    {{1, 0, 0, NULL, 0.5, 0, 0, 0}, "duration_s"},
    {{1, 0, 0, NULL, 601.0, 0, 0, 0}, "duration_s"},
    {{1, 0, 0, NULL, -3.0, 0, 0, 0}, "duration_s"},
    {{1, 0, 0, NULL, NAN, 0, 0, 0}, "duration_s"},
    {{1, 0, 0, NULL, 0, 9.0, 0, 0}, "fps"},
    {{1, 0, 0, NULL, 0, 1001.0, 0, 0}, "fps"},
    {{1, 0, 0, NULL, 0, INFINITY, 0, 0}, "fps"},
    {{1, 0, 0, NULL, 0, 0, -1, 0}, "extra_people"},
    {{1, 0, 0, NULL, 0, 0, 65, 0}, "extra_people"},
};

START_TEST(test_bad_desc) {
    char dir[256];
    ck_assert_ptr_nonnull(sw_test_temp_dir(dir, sizeof dir));
    sw_error err;
    ck_assert_int_eq(sw_gen_write_set(&bad_descs[_i].desc, dir, NULL, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(err.result, SW_ERROR_INVALID_ARGUMENT);
    ck_assert_msg(strncmp(err.message, bad_descs[_i].field, strlen(bad_descs[_i].field)) == 0,
                  "message '%s' does not name %s", err.message, bad_descs[_i].field);
    sw_bvh b;
    ck_assert_int_eq(sw_gen_walk(&bad_descs[_i].desc, 0, 0.0, &b, NULL), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_ptr_null(b.values);
    char manifest[512];
    snprintf(manifest, sizeof manifest, "%s/manifest.tsv", dir);
    FILE *f = fopen(manifest, "r");
    ck_assert_ptr_null(f); /* nothing written */
    ck_assert_int_eq(sw_test_remove_dir(dir), 0);
}
END_TEST

START_TEST(test_bad_walk_args) {
    sw_gen_desc d = {0};
    sw_bvh b;
    sw_gen_contacts c;
    ck_assert_int_eq(sw_gen_walk(&d, -1, 0.0, &b, &c), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(c.count, 0);
    ck_assert_ptr_null(c.frames);
    ck_assert_int_eq(sw_gen_walk(&d, 0, 30.5, &b, NULL), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_gen_walk(&d, 0, -31.0, &b, NULL), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_gen_walk(&d, 0, NAN, &b, NULL), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_gen_walk(&d, 0, 0.0, NULL, NULL), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_gen_walk(NULL, 0, 0.0, &b, NULL), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_gen_walk(&d, 6 + 64, 0.0, &b, NULL), SW_ERROR_INVALID_ARGUMENT);
    sw_error err;
    ck_assert_int_eq(sw_gen_write_set(&d, NULL, NULL, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_gen_write_set(&d, "", NULL, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_gen_write_set(NULL, "/tmp", NULL, &err), SW_ERROR_INVALID_ARGUMENT);
    /* an extra person (index past the set) is a valid request */
    d.duration_s = 1.0;
    ck_assert_int_eq(sw_gen_walk(&d, 6, 0.0, &b, NULL), SW_OK);
    sw_bvh_free(&b);
    sw_gen_contacts_free(&c); /* zeroed: fine */
    sw_gen_contacts_free(NULL);
}
END_TEST

/* One of the other layouts (gen --skeleton) as docs/generator.md states it. */
typedef struct gen_layout {
    const char *name;
    int joints, channels, rest_frame;
    const char *bones[4][2]; /* the layout's joints at each end of: left thigh, shin, upper arm, forearm */
} gen_layout;

static const gen_layout other_layouts[] = {
    {"cmu", 43, 132, 0, {{"lThigh", "lShin"}, {"lShin", "lFoot"}, {"lShldr", "lForeArm"}, {"lForeArm", "lHand"}}},
    {"mixamo", 29, 90, 1,
     {{"mixamorig:LeftUpLeg", "mixamorig:LeftLeg"}, {"mixamorig:LeftLeg", "mixamorig:LeftFoot"},
      {"mixamorig:LeftArm", "mixamorig:LeftForeArm"}, {"mixamorig:LeftForeArm", "mixamorig:LeftHand"}}},
    {"max", 31, 96, 0, {{"LeftHip", "LeftKnee"}, {"LeftKnee", "LeftAnkle"}, {"LeftShoulder", "LeftElbow"}, {"LeftElbow", "LeftWrist"}}},
};

/* The layout's walk has its stated counts, and the standard walk's contacts one frame later
 * past a rest frame. */
static void same_counts_and_contacts(const gen_layout *l, const sw_bvh *walk, const sw_gen_contacts *contacts,
                                     const sw_bvh *standard, const sw_gen_contacts *standard_contacts) {
    ck_assert_int_eq(walk->skeleton.joint_count, l->joints);
    ck_assert_int_eq(walk->skeleton.channel_count, l->channels);
    ck_assert_int_eq(walk->frame_count, standard->frame_count + l->rest_frame);
    ck_assert_int_eq(contacts->count, standard_contacts->count);
    for (int i = 0; i < contacts->count; i++) ck_assert_int_eq(contacts->frames[i], standard_contacts->frames[i] + l->rest_frame);
    sw_skeleton named;
    ck_assert_int_eq(sw_gen_skeleton(l->name, &named), SW_OK);
    ck_assert_int_eq(named.channel_count, l->channels);
    sw_skeleton_free(&named);
}

/* The layout's thigh, shin, upper arm and forearm point where the standard's do in every frame
 * (ws: the standard walk's world joints, frame by frame). */
static void same_bone_directions(const gen_layout *l, const sw_bvh *walk, const sw_bvh *standard, const sw_joint_world *ws) {
    static const int standard_bones[4][2] = {
        {SW__J_LUPLEG, SW__J_LLEG}, {SW__J_LLEG, SW__J_LFOOT}, {SW__J_LARM, SW__J_LFOREARM},
        {SW__J_LFOREARM, SW__J_LHAND}};
    sw_joint_world *wv;
    ck_assert_int_eq(sw_fk_bvh(walk, &wv), SW_OK);
    const int J = walk->skeleton.joint_count;
    for (int b = 0; b < 4; b++) {
        int a0 = sw_skeleton_find_joint(&walk->skeleton, l->bones[b][0]);
        int a1 = sw_skeleton_find_joint(&walk->skeleton, l->bones[b][1]);
        ck_assert(a0 >= 0 && a1 >= 0);
        for (int f = 0; f < standard->frame_count; f++) {
            const sw_joint_world *p = ws + (size_t)f * SW__J_COUNT, *q = wv + (size_t)(f + l->rest_frame) * (size_t)J;
            double u[3], w[3], uu = 0, ww = 0, uw = 0;
            for (int k = 0; k < 3; k++) {
                u[k] = p[standard_bones[b][1]].position[k] - p[standard_bones[b][0]].position[k];
                w[k] = q[a1].position[k] - q[a0].position[k];
                uu += u[k] * u[k];
                ww += w[k] * w[k];
                uw += u[k] * w[k];
            }
            /* float positions of bones 25-45 cm long: 1e-5 rad is a thousand times their rounding */
            ck_assert_msg(1.0 - uw / sqrt(uu * ww) < 1e-10, "%s bone %d frame %d: cos %.12f", l->name, b, f,
                          uw / sqrt(uu * ww));
        }
    }
    free(wv);
}

/* The layout's own orders: CMU's root Z Y X, the rest Z X Y; 131's legs Z Y X, arms Z X Y; and
 * an unknown layout refused. */
static void layout_orders_and_unknown_name(void) {
    sw_skeleton cmu, max;
    ck_assert_int_eq(sw_gen_skeleton("cmu", &cmu), SW_OK);
    ck_assert_int_eq(sw_gen_skeleton("max", &max), SW_OK);
    sw_rotation_order o;
    ck_assert(sw_joint_rotation_order(&cmu.joints[0], &o) && o == SW_ORDER_ZYX);
    ck_assert(sw_joint_rotation_order(&cmu.joints[sw_skeleton_find_joint(&cmu, "lShin")], &o) && o == SW_ORDER_ZXY);
    ck_assert(sw_joint_rotation_order(&max.joints[sw_skeleton_find_joint(&max, "LeftKnee")], &o) && o == SW_ORDER_ZYX);
    ck_assert(sw_joint_rotation_order(&max.joints[sw_skeleton_find_joint(&max, "LeftElbow")], &o) && o == SW_ORDER_ZXY);
    sw_skeleton_free(&cmu);
    ck_assert_int_eq(sw_gen_skeleton("bogus", &cmu), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_ptr_null(cmu.joints);
    sw_gen_desc desc = {0};
    desc.duration_s = 2;
    desc.skeleton = "bogus";
    sw_bvh none;
    ck_assert_int_eq(sw_gen_walk(&desc, 0, 0.0, &none, NULL), SW_ERROR_INVALID_ARGUMENT);
    sw_skeleton_free(&max);
}

/* The other layouts (gen --skeleton): their counts and Euler orders as stated
 * (docs/generator.md), and the same motion in the world as the standard character's, uphill
 * and downhill: the thigh, shin, upper arm and forearm bones point where the standard's do in
 * every frame, to the float rounding of the forward kinematics; the known contacts are the
 * standard walk's, one frame later past a rest frame. */
START_TEST(test_other_layouts) {
    ck_assert_str_eq(sw_gen_skeleton_name(0), "builtin");
    ck_assert_ptr_null(sw_gen_skeleton_name(4));
    sw_gen_desc desc = {0};
    desc.duration_s = 2;
    sw_bvh standard;
    sw_gen_contacts standard_contacts;
    const double slope = _i ? -15.0 : 10.0; /* uphill, and downhill where the calibrated legs differ most */
    ck_assert_int_eq(sw_gen_walk(&desc, 0, slope, &standard, &standard_contacts), SW_OK);
    sw_joint_world *ws;
    ck_assert_int_eq(sw_fk_bvh(&standard, &ws), SW_OK);
    for (size_t v = 0; v < sizeof other_layouts / sizeof other_layouts[0]; v++) {
        const gen_layout *l = &other_layouts[v];
        desc.skeleton = l->name;
        sw_bvh walk;
        sw_gen_contacts contacts;
        ck_assert_int_eq(sw_gen_walk(&desc, 0, slope, &walk, &contacts), SW_OK);
        same_counts_and_contacts(l, &walk, &contacts, &standard, &standard_contacts);
        same_bone_directions(l, &walk, &standard, ws);
        sw_gen_contacts_free(&contacts);
        sw_bvh_free(&walk);
    }
    layout_orders_and_unknown_name();
    free(ws);
    sw_gen_contacts_free(&standard_contacts);
    sw_bvh_free(&standard);
}
END_TEST

Suite *sw_gen_suite(void) {
    Suite *s = suite_create("gen");
    TCase *tc = tcase_create("character");
    tcase_add_test(tc, test_skeleton);
    tcase_add_test(tc, test_fk_signs);
    suite_add_tcase(s, tc);
    tc = tcase_create("walks");
    tcase_add_test(tc, test_deterministic);
    tcase_add_test(tc, test_belt_contact);
    tcase_add_test(tc, test_contacts);
    tcase_add_test(tc, test_slope_trend);
    tcase_add_test(tc, test_downhill);
    tcase_add_test(tc, test_people_differ);
    tcase_add_loop_test(tc, test_other_layouts, 0, 2);
    suite_add_tcase(s, tc);
    tc = tcase_create("set");
    tcase_add_test(tc, test_write_set);
    tcase_add_loop_test(tc, test_bad_desc, 0, (int)(sizeof bad_descs / sizeof bad_descs[0]));
    tcase_add_test(tc, test_bad_walk_args);
    suite_add_tcase(s, tc);
    return s;
}
