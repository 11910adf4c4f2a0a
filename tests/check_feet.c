/* The feet (src/legs.c, src/foot_ik.c, src/contacts.c; docs/runtime.md, "Feet on the ground"):
 * the foot IK against the test's own forward kinematics of its output (the ankle reaches its
 * target, the foot turns to the ground's normal, a raised ground raises the pelvis), bad input
 * (a ground that is not finite, of zero normal or too steep, out of reach, far above the
 * pelvis), the stance foot held where it landed while the character moves, and the root
 * motion's displacement. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"

Suite *sw_feet_suite(void);

static const double slopes[] = {0.0, 10.0, 20.0};

static struct fixture {
    int ready;
    sw_gen_desc gen;      /* the set the model is fitted on */
    sw_model *model;
    sw_skeleton skeleton; /* the generator's standard character */
    int C, J, feet[2], legs[2][3]; /* hip, knee, ankle of each leg */
    sw_level_cycle cycle; /* person 0's level cycle */
    sw_walk *walk;        /* bound with both feet */
    sw_walk *bare;        /* bound without feet: no legs */
    float leg;            /* thigh + shin */
} fx;

static void fixture_setup(void) {
    if (fx.ready) return;
    sw_gen_desc g = {0};
    g.seed = 909;
    g.people = 3;
    g.slope_count = 3;
    g.slopes_deg = slopes;
    g.duration_s = 6.0;
    fx.gen = g;
    sw_test_fit_model(&g, NULL, &fx.model);
    if (sw_gen_standard_skeleton(&fx.skeleton) != SW_OK) abort();
    fx.C = fx.skeleton.channel_count;
    fx.J = fx.skeleton.joint_count;
    fx.feet[0] = sw_skeleton_find_foot(&fx.skeleton, 1);
    fx.feet[1] = sw_skeleton_find_foot(&fx.skeleton, 0);
    for (int f = 0; f < 2; f++) {
        fx.legs[f][2] = fx.feet[f];
        fx.legs[f][1] = fx.skeleton.joints[fx.feet[f]].parent;
        fx.legs[f][0] = fx.skeleton.joints[fx.legs[f][1]].parent;
    }
    const double *k = fx.skeleton.joints[fx.legs[0][1]].offset, *a = fx.skeleton.joints[fx.legs[0][2]].offset;
    fx.leg = (float)(sqrt(k[0] * k[0] + k[1] * k[1] + k[2] * k[2]) + sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]));
    sw_test_level_cycle(&g, 0, 0.0, &fx.cycle);
    sw_walk_desc wd = sw_level_cycle_walk_desc(&fx.cycle);
    if (sw_walk_create(fx.model, &wd, &fx.bare) != SW_OK) abort();
    wd.size = sizeof wd;
    wd.right_foot = fx.feet[0];
    wd.left_foot = fx.feet[1];
    if (sw_walk_create(fx.model, &wd, &fx.walk) != SW_OK) abort();
    fx.ready = 1;
}

static void fixture_teardown(void) {}

/* ---------------------------------------------------------------------------------------
 * The test's own forward kinematics of a pose of local rotations: world rotation matrices
 * (column-major) and positions of every joint, the character placed at `at`, unturned.
 * ------------------------------------------------------------------------------------- */

static void quat_mat(const float *q, double m[9]) {
    double x = q[0], y = q[1], z = q[2], w = q[3];
    double r[9] = {1 - 2 * (y * y + z * z), 2 * (x * y + z * w),     2 * (x * z - y * w),
                   2 * (x * y - z * w),     1 - 2 * (x * x + z * z), 2 * (y * z + x * w),
                   2 * (x * z + y * w),     2 * (y * z - x * w),     1 - 2 * (x * x + y * y)};
    memcpy(m, r, sizeof r);
}

static void mat_mul(const double a[9], const double b[9], double out[9]) {
    double r[9];
    for (int c = 0; c < 3; c++)
        for (int k = 0; k < 3; k++) r[3 * c + k] = a[k] * b[3 * c] + a[3 + k] * b[3 * c + 1] + a[6 + k] * b[3 * c + 2];
    memcpy(out, r, sizeof r);
}

static void fk(const float *rotations, const float root[3], const double at[3], double (*R)[9], double (*p)[3]) {
    for (int j = 0; j < fx.J; j++) {
        const sw_joint *joint = &fx.skeleton.joints[j];
        double local[9];
        quat_mat(rotations + 4 * j, local);
        if (j == 0) {
            memcpy(R[0], local, sizeof local);
            for (int k = 0; k < 3; k++) p[0][k] = at[k] + joint->offset[k] + root[k];
            continue;
        }
        const double *P = R[joint->parent];
        for (int k = 0; k < 3; k++)
            p[j][k] = p[joint->parent][k] + P[k] * joint->offset[0] + P[3 + k] * joint->offset[1] + P[6 + k] * joint->offset[2];
        mat_mul(P, local, R[j]);
    }
}

/* One pose's placements by fk(). */
typedef struct placed {
    double (*R)[9];
    double (*p)[3];
} placed;

static placed placed_make(void) {
    placed out = {malloc((size_t)fx.J * sizeof *out.R), malloc((size_t)fx.J * sizeof *out.p)};
    ck_assert(out.R && out.p);
    return out;
}

static void placed_free(placed *a) {
    free(a->R);
    free(a->p);
}

/* A character on the fixture's walk at a phase and slope, and its quaternion pose. */
static sw_character *posed(const sw_walk *walk, float phase, float slope, float *rotations, float root[3]) {
    sw_character_desc cd = {0};
    cd.walk = walk;
    cd.start_phase = phase;
    cd.start_slope = slope;
    cd.extrapolation = 2.0f;
    sw_character *ch = NULL;
    ck_assert_int_eq(sw_character_create(fx.model, &cd, &ch), SW_OK);
    ck_assert_int_eq(sw_character_pose_quat(ch, rotations, 4 * (size_t)fx.J, root), SW_OK);
    return ch;
}

/* The IK's input for a plane of `slope` degrees through (0, height, 0), both feet standing. */
static sw_foot_ik_input plane_input(float slope, float height, const float *stance) {
    sw_foot_ik_input in = {0};
    in.size = sizeof in;
    in.weight = 1.0f;
    in.stance = stance;
    float a = slope * 3.14159265f / 180.0f;
    for (int f = 0; f < 2; f++) {
        in.ground[f].point[1] = height;
        in.ground[f].normal[1] = cosf(a);
        in.ground[f].normal[2] = -sinf(a);
    }
    return in;
}

static int all_finite(const float *x, int n) {
    for (int i = 0; i < n; i++)
        if (!isfinite(x[i])) return 0;
    return 1;
}

/* ---------------------------------------------------------------------------------------
 * The solution
 * ------------------------------------------------------------------------------------- */

/* Weight 0 gives the pose back: each rotation slerped 0 of the way is the pose's (to the float
 * rounding of one normalisation, 1e-6), the root exactly. */
START_TEST(test_weight_zero_returns_the_pose) {
    float *q = malloc(4 * (size_t)fx.J * sizeof *q), *q0 = malloc(4 * (size_t)fx.J * sizeof *q0), root[3], root0[3];
    const float stance[2] = {1.0f, 1.0f};
    sw_character *ch = posed(fx.walk, 0.2f, 10.0f, q, root);
    memcpy(q0, q, 4 * (size_t)fx.J * sizeof *q);
    memcpy(root0, root, sizeof root);
    sw_foot_ik_input in = plane_input(10.0f, 4.0f, stance);
    in.weight = 0.0f;
    ck_assert_int_eq(sw_character_foot_ik(ch, &in, q, 4 * (size_t)fx.J, root, NULL), SW_OK);
    double worst = 0.0;
    for (int i = 0; i < 4 * fx.J; i++) worst = fmax(worst, fabs(q[i] - q0[i]));
    ck_assert_msg(worst < 1e-6, "weight 0 moved a rotation component by %g", worst);
    ck_assert(memcmp(root, root0, sizeof root) == 0);
    sw_character_destroy(ch);
    free(q);
    free(q0);
}
END_TEST

/* The output is what the result says: the test's own FK of the IK'd pose puts each ankle where
 * out->foot_position says (float FK through four joints: 1e-3 cm), and with both feet standing
 * on a ground 3 cm above the pose's plane the pelvis rises by those 3 cm (the pull onto the
 * ground moves each foot by the same amount on a plane parallel to the pose's) and each ankle
 * by 3 cm too, within 0.3 (the foot's lowest point is pulled onto the ground, and the pose's own
 * height over its plane in the level walk is a few millimetres at most). */
START_TEST(test_raised_ground_raises_feet_and_pelvis) {
    const int J = fx.J;
    float *q = malloc(4 * (size_t)J * sizeof *q), root[3];
    placed after = placed_make();
    const double at[3] = {0, 0, 0};
    const float stance[2] = {1.0f, 1.0f};
    /* phase 0.05: both feet down (double support after the right heel strike) */
    sw_character *ch = posed(fx.walk, 0.05f, 0.0f, q, root);
    sw_foot_ik_input level = plane_input(0.0f, 0.0f, stance);
    sw_foot_ik_result flat;
    ck_assert_int_eq(sw_character_foot_ik(ch, &level, q, 4 * (size_t)J, root, &flat), SW_OK);
    sw_character_destroy(ch);
    ch = posed(fx.walk, 0.05f, 0.0f, q, root);
    sw_foot_ik_input in = plane_input(0.0f, 3.0f, stance);
    sw_foot_ik_result res;
    ck_assert_int_eq(sw_character_foot_ik(ch, &in, q, 4 * (size_t)J, root, &res), SW_OK);
    fk(q, root, at, after.R, after.p);
    for (int f = 0; f < 2; f++) {
        ck_assert(res.grounded[f] && res.reached[f]);
        const double *a = after.p[fx.feet[f]];
        for (int k = 0; k < 3; k++)
            ck_assert_msg(fabs(a[k] - res.foot_position[f][k]) < 1e-3, "foot %d axis %d: FK %g, result %g", f, k, a[k],
                          (double)res.foot_position[f][k]);
        double rise = a[1] - flat.foot_position[f][1];
        ck_assert_msg(fabs(rise - 3.0) < 0.3, "foot %d rose by %g", f, rise);
    }
    ck_assert_msg(fabs(res.pelvis_offset - flat.pelvis_offset - 3.0) < 0.3, "the pelvis moved by %g",
                  (double)(res.pelvis_offset - flat.pelvis_offset));
    ck_assert_int_eq(res.clamped, 0);
    sw_character_destroy(ch);
    free(q);
    placed_free(&after);
}
END_TEST

/* A standing foot turns by the rotation from the pose's plane's normal to the ground's: on a
 * ground tilted 12 degrees across (about +Z) under the right foot, R_after R_before^T takes the
 * plane's normal onto the ground's (float rotations: 1e-4). */
START_TEST(test_standing_foot_turns_to_the_normal) {
    const int J = fx.J;
    float *q = malloc(4 * (size_t)J * sizeof *q), root[3];
    placed before = placed_make(), after = placed_make();
    const double at[3] = {0, 0, 0};
    const float stance[2] = {1.0f, 1.0f};
    sw_character *ch = posed(fx.walk, 0.2f, 0.0f, q, root);
    fk(q, root, at, before.R, before.p);
    sw_foot_ik_input in = plane_input(0.0f, 0.0f, stance);
    const double tilt = 12.0 * 3.14159265358979 / 180.0;
    in.ground[0].normal[0] = (float)-sin(tilt);
    in.ground[0].normal[1] = (float)cos(tilt);
    in.ground[0].normal[2] = 0.0f;
    in.ground[0].point[0] = (float)before.p[fx.feet[0]][0];
    in.ground[0].point[2] = (float)before.p[fx.feet[0]][2];
    sw_foot_ik_result res;
    ck_assert_int_eq(sw_character_foot_ik(ch, &in, q, 4 * (size_t)J, root, &res), SW_OK);
    fk(q, root, at, after.R, after.p);
    const double *a = after.R[fx.feet[0]], *b = before.R[fx.feet[0]];
    /* turn = a b^T applied to (0, 1, 0): row 1 of b^T is b's column 1 ... done by hand */
    double up_local[3] = {b[1], b[4], b[7]}; /* b^T (0, 1, 0) */
    double turned[3];
    for (int k = 0; k < 3; k++) turned[k] = a[k] * up_local[0] + a[3 + k] * up_local[1] + a[6 + k] * up_local[2];
    ck_assert_msg(fabs(turned[0] - (double)in.ground[0].normal[0]) < 1e-4 && fabs(turned[1] - (double)in.ground[0].normal[1]) < 1e-4 &&
                      fabs(turned[2]) < 1e-4,
                  "the foot turned the normal to (%g, %g, %g)", turned[0], turned[1], turned[2]);
    sw_character_destroy(ch);
    free(q);
    placed_free(&before);
    placed_free(&after);
}
END_TEST

/* ---------------------------------------------------------------------------------------
 * Bad input
 * ------------------------------------------------------------------------------------- */

/* A ground far below: the pelvis goes down its half leg and says so, the legs point straight
 * at their targets (the ankle a full, 0.9995, leg's length from the hip, 0.1 % for float), and
 * nothing is NaN. */
START_TEST(test_ground_out_of_reach) {
    const int J = fx.J;
    float *q = malloc(4 * (size_t)J * sizeof *q), root[3];
    placed after = placed_make();
    const float stance[2] = {1.0f, 1.0f};
    sw_character *ch = posed(fx.walk, 0.2f, 0.0f, q, root);
    sw_foot_ik_input in = plane_input(0.0f, -300.0f, stance);
    sw_foot_ik_result res;
    ck_assert_int_eq(sw_character_foot_ik(ch, &in, q, 4 * (size_t)J, root, &res), SW_OK);
    ck_assert(all_finite(q, 4 * J) && all_finite(root, 3));
    ck_assert_int_eq(res.clamped, 1);
    ck_assert_float_eq_tol(res.pelvis_offset, -0.5f * fx.leg, 1e-3f);
    const double at[3] = {0, 0, 0};
    fk(q, root, at, after.R, after.p);
    for (int f = 0; f < 2; f++) {
        ck_assert_int_eq(res.reached[f], 0);
        const double *h = after.p[fx.legs[f][0]], *a = after.p[fx.legs[f][2]];
        double d = sqrt((a[0] - h[0]) * (a[0] - h[0]) + (a[1] - h[1]) * (a[1] - h[1]) + (a[2] - h[2]) * (a[2] - h[2]));
        ck_assert_msg(fabs(d - 0.9995 * fx.leg) < 1e-3 * fx.leg, "leg %d spans %g of %g", f, d, (double)fx.leg);
        ck_assert_msg(a[1] < h[1] - 0.99 * fx.leg, "leg %d does not point down at its target", f);
    }
    sw_character_destroy(ch);
    free(q);
    placed_free(&after);
}
END_TEST

/* A ground far above the pelvis: the pelvis goes up its quarter leg, says so, and every output
 * is finite. */
START_TEST(test_ground_above_the_pelvis) {
    float *q = malloc(4 * (size_t)fx.J * sizeof *q), root[3];
    const float stance[2] = {1.0f, 1.0f};
    sw_character *ch = posed(fx.walk, 0.2f, 0.0f, q, root);
    sw_foot_ik_input in = plane_input(0.0f, 250.0f, stance);
    sw_foot_ik_result res;
    ck_assert_int_eq(sw_character_foot_ik(ch, &in, q, 4 * (size_t)fx.J, root, &res), SW_OK);
    ck_assert(all_finite(q, 4 * fx.J) && all_finite(root, 3));
    ck_assert_int_eq(res.clamped, 1);
    ck_assert_float_eq_tol(res.pelvis_offset, 0.25f * fx.leg, 1e-3f);
    for (int f = 0; f < 2; f++) ck_assert(all_finite(res.foot_position[f], 3));
    sw_character_destroy(ch);
    free(q);
}
END_TEST

/* A bad ground under one foot (not finite, a zero normal, a normal that is not up): that leg
 * keeps its pose exactly, the other foot is solved. */
START_TEST(test_bad_ground_keeps_the_pose) {
    const int J = fx.J;
    float *q = malloc(4 * (size_t)J * sizeof *q), *q0 = malloc(4 * (size_t)J * sizeof *q0), root[3];
    const float stance[2] = {1.0f, 1.0f};
    for (int bad = 0; bad < 4; bad++) {
        sw_character *ch = posed(fx.walk, 0.2f, 0.0f, q, root);
        memcpy(q0, q, 4 * (size_t)J * sizeof *q);
        sw_foot_ik_input in = plane_input(0.0f, 2.0f, stance);
        if (bad == 0) in.ground[1].point[1] = NAN;
        if (bad == 1) in.ground[1].normal[0] = INFINITY;
        if (bad == 2) in.ground[1].normal[1] = 0.0f;
        if (bad == 3) in.ground[1].normal[0] = 1.0f, in.ground[1].normal[1] = 0.05f;
        sw_foot_ik_result res;
        ck_assert_int_eq(sw_character_foot_ik(ch, &in, q, 4 * (size_t)J, root, &res), SW_OK);
        ck_assert(all_finite(q, 4 * J) && all_finite(root, 3));
        ck_assert_int_eq(res.grounded[1], 0);
        ck_assert_int_eq(res.grounded[0], 1);
        for (int k = 0; k < 3; k++) {
            int j = fx.legs[1][k], moved = memcmp(q + 4 * j, q0 + 4 * j, 4 * sizeof *q) != 0;
            ck_assert_msg(!moved, "case %d: the left leg's joint %d moved", bad, j);
        }
        ck_assert_msg(memcmp(q + 4 * fx.feet[0], q0 + 4 * fx.feet[0], 4 * sizeof *q) != 0,
                      "case %d: the right foot was not solved", bad);
        sw_character_destroy(ch);
    }
    free(q);
    free(q0);
}
END_TEST

/* Refused input writes nothing: the rotations and the root stay bit for bit. */
START_TEST(test_bad_input_is_refused) {
    const int J = fx.J;
    float *q = malloc(4 * (size_t)J * sizeof *q), *q0 = malloc(4 * (size_t)J * sizeof *q0), root[3], root0[3];
    const float stance[2] = {1.0f, 1.0f}, bad_stance[2] = {1.5f, 0.0f};
    sw_character *ch = posed(fx.walk, 0.2f, 0.0f, q, root);
    memcpy(q0, q, 4 * (size_t)J * sizeof *q);
    memcpy(root0, root, sizeof root);
    const size_t cap = 4 * (size_t)J;
    sw_foot_ik_input in = plane_input(0.0f, 0.0f, stance);
    ck_assert_int_eq(sw_character_foot_ik(NULL, &in, q, cap, root, NULL), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_character_foot_ik(ch, NULL, q, cap, root, NULL), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_character_foot_ik(ch, &in, q, cap - 1, root, NULL), SW_ERROR_BUFFER_TOO_SMALL);
    sw_foot_ik_input e = in;
    e.size = 3;
    ck_assert_int_eq(sw_character_foot_ik(ch, &e, q, cap, root, NULL), SW_ERROR_INVALID_ARGUMENT);
    e = in;
    e.weight = 1.5f;
    ck_assert_int_eq(sw_character_foot_ik(ch, &e, q, cap, root, NULL), SW_ERROR_INVALID_ARGUMENT);
    e.weight = NAN;
    ck_assert_int_eq(sw_character_foot_ik(ch, &e, q, cap, root, NULL), SW_ERROR_INVALID_ARGUMENT);
    e = in;
    e.stance = bad_stance;
    ck_assert_int_eq(sw_character_foot_ik(ch, &e, q, cap, root, NULL), SW_ERROR_INVALID_ARGUMENT);
    e = in;
    e.clearance = -1.0f;
    ck_assert_int_eq(sw_character_foot_ik(ch, &e, q, cap, root, NULL), SW_ERROR_INVALID_ARGUMENT);
    e = in;
    e.root_position[2] = NAN;
    ck_assert_int_eq(sw_character_foot_ik(ch, &e, q, cap, root, NULL), SW_ERROR_NON_FINITE);
    e = in;
    e.root_rotation[1] = INFINITY;
    ck_assert_int_eq(sw_character_foot_ik(ch, &e, q, cap, root, NULL), SW_ERROR_NON_FINITE);
    e = in;
    e.root_rotation[0] = 1e-20f; /* a rotation too short to make unit */
    ck_assert_int_eq(sw_character_foot_ik(ch, &e, q, cap, root, NULL), SW_ERROR_INVALID_ARGUMENT);
    float saved = q[4 * fx.legs[0][1] + 2];
    q[4 * fx.legs[0][1] + 2] = NAN; /* a leg joint's rotation */
    ck_assert_int_eq(sw_character_foot_ik(ch, &in, q, cap, root, NULL), SW_ERROR_NON_FINITE);
    q[4 * fx.legs[0][1] + 2] = saved;
    root[1] = INFINITY;
    ck_assert_int_eq(sw_character_foot_ik(ch, &in, q, cap, root, NULL), SW_ERROR_NON_FINITE);
    root[1] = root0[1];
    ck_assert(memcmp(q, q0, cap * sizeof *q) == 0);
    ck_assert(memcmp(root, root0, sizeof root) == 0);
    sw_character_destroy(ch);
    /* a walk bound without feet has no legs */
    ch = posed(fx.bare, 0.2f, 0.0f, q, root);
    ck_assert_int_eq(sw_character_foot_ik(ch, &in, q, cap, root, NULL), SW_ERROR_INVALID_ARGUMENT);
    sw_character_destroy(ch);
    free(q);
    free(q0);
}
END_TEST

/* Feet named in the walk desc must be legs: the root, a joint whose parent is the root, the same
 * foot twice and a joint out of range are refused; a desc of 0.2's size (before the feet's
 * fields) binds without legs. */
START_TEST(test_feet_must_be_legs) {
    sw_walk_desc wd = sw_level_cycle_walk_desc(&fx.cycle);
    wd.size = sizeof wd;
    sw_walk *w = NULL;
    const int spine = 1, up_leg = fx.legs[0][0];
    const int bad[][2] = {{0, fx.feet[1]}, {spine, fx.feet[1]}, {up_leg, fx.feet[1]}, {fx.feet[0], fx.feet[0]},
                          {fx.J, fx.feet[1]}, {-1, fx.feet[1]}};
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        wd.right_foot = bad[k][0];
        wd.left_foot = bad[k][1];
        if (wd.right_foot == 0) continue; /* 0 is "the model's", not a joint */
        ck_assert_msg(sw_walk_create(fx.model, &wd, &w) == SW_ERROR_INVALID_ARGUMENT, "feet %d, %d bound", bad[k][0],
                      bad[k][1]);
        ck_assert_ptr_null(w);
    }
    float offsets[3 * 64] = {0};
    for (int j = 0; j < fx.J; j++)
        for (int a = 0; a < 3; a++) offsets[3 * j + a] = (float)fx.skeleton.joints[j].offset[a];
    offsets[3 * fx.legs[0][1] + 1] = NAN;
    wd.right_foot = fx.feet[0];
    wd.left_foot = fx.feet[1];
    wd.joint_offsets = offsets;
    ck_assert_int_eq(sw_walk_create(fx.model, &wd, &w), SW_ERROR_NON_FINITE);
    wd.joint_offsets = NULL;
    /* the layout before the feet: its size is known, the feet read as 0 */
    wd.size = (uint32_t)(offsetof(sw_walk_desc, allocator) + sizeof(sw_allocator));
    ck_assert_int_eq(sw_walk_create(fx.model, &wd, &w), SW_OK);
    float q[4 * 64], root[3];
    const float stance[2] = {1.0f, 1.0f};
    sw_character *ch = posed(w, 0.2f, 0.0f, q, root);
    sw_foot_ik_input in = plane_input(0.0f, 0.0f, stance);
    ck_assert_int_eq(sw_character_foot_ik(ch, &in, q, sizeof q / sizeof *q, root, NULL), SW_ERROR_INVALID_ARGUMENT);
    sw_character_destroy(ch);
    sw_walk_destroy(w);
}
END_TEST

/* ---------------------------------------------------------------------------------------
 * The hold: a standing foot stays where it landed
 * ------------------------------------------------------------------------------------- */

/* The character plays its walk at 20 degrees and moves forward by its root motion on the
 * plane; the right foot stands (stance weight 1) from phase 0.1 to 0.45. Its ball (the
 * generator's: 2 cm below the toe joint in the toe's frame, docs/generator.md), held once it
 * is the lower contact point, stays within 0.1 cm over phases 0.25-0.4: the IK holds its own
 * ball, found on the level walk straight below the toe joint where the toe lies lowest, which
 * is the generator's point turned by the toe's angle there (a degree or two: 2 cm x sin 2 deg
 * = 0.07 cm as the foot rolls); float FK through six joints a few metres out adds 1e-3.
 * Without the IK the ball moves, in the world, by what the pose's foot does against the root
 * motion (centimetres). */
static double toe_travel(int ik) {
    const int J = fx.J;
    float *q = malloc(4 * (size_t)J * sizeof *q), root[3];
    placed w = placed_make();
    sw_character *ch = posed(fx.walk, 0.0f, 20.0f, q, root);
    double at[3] = {0, 0, 0}, lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    const int toe = fx.feet[0] + 1;
    ck_assert_str_eq(fx.skeleton.joints[toe].name, "RightToe");
    for (int i = 0; i < 300; i++) {
        sw_character_update(ch, 1.0f / 120.0f, 20.0f);
        float step[3];
        sw_character_root_motion(ch, step);
        for (int k = 0; k < 3; k++) at[k] += step[k];
        sw_character_state st;
        sw_character_get_state(ch, &st);
        sw_character_pose_quat(ch, q, 4 * (size_t)J, root);
        float stance[2] = {st.phase > 0.1f && st.phase < 0.45f ? 1.0f : 0.0f, 0.0f};
        sw_foot_ik_input in = plane_input(20.0f, 0.0f, stance);
        for (int k = 0; k < 3; k++) in.root_position[k] = (float)at[k];
        if (ik) ck_assert_int_eq(sw_character_foot_ik(ch, &in, q, 4 * (size_t)J, root, NULL), SW_OK);
        if (i < 150 || st.phase < 0.25f || st.phase > 0.4f) continue; /* the second cycle */
        fk(q, root, at, w.R, w.p);
        for (int k = 0; k < 3; k++) {
            double ball = w.p[toe][k] - 2.0 * w.R[toe][3 + k]; /* (0, -2, 0) in the toe's frame */
            lo[k] = fmin(lo[k], ball);
            hi[k] = fmax(hi[k], ball);
        }
    }
    sw_character_destroy(ch);
    free(q);
    placed_free(&w);
    return fmax(hi[0] - lo[0], fmax(hi[1] - lo[1], hi[2] - lo[2]));
}

START_TEST(test_standing_foot_is_held) {
    double with = toe_travel(1), without = toe_travel(0);
    fprintf(stderr, "feet hold: the standing ball moves %.3f cm with the IK, %.2f without\n", with, without);
    ck_assert_msg(with < 0.1, "the held ball moved %g", with);
    ck_assert_msg(without > 1.0, "the pose's ball stands still without the IK (%g): the test proves nothing", without);
}
END_TEST

/* ---------------------------------------------------------------------------------------
 * Root motion
 * ------------------------------------------------------------------------------------- */

/* The displacement of a step: the step times the stride at the slope in use (ground_speed x
 * T_own x stride(slope) / stride(0)) along a plane of that slope; set_phase counts the short way
 * round; a paused update moves nothing; update_slope leaves the last step. */
START_TEST(test_root_motion) {
    sw_walk_info wi;
    sw_walk_get_info(fx.walk, &wi);
    sw_model_gait g;
    ck_assert_int_eq(sw_model_get_gait(fx.model, 0, &g), SW_OK);
    const double ground = fx.cycle.travel.ground_speed, own = wi.duration;
    float q[4 * 64], root[3], d[3];
    sw_character *ch = posed(fx.walk, 0.0f, 20.0f, q, root);
    sw_character_state st;
    ck_assert_int_eq(sw_character_update(ch, 0.01f, 20.0f), SW_OK);
    sw_character_get_state(ch, &st);
    ck_assert_int_eq(sw_character_root_motion(ch, d), SW_OK);
    double stride = ground * own * (g.stride_intercept + 20.0 * g.stride_slope) / g.stride_intercept;
    double step = 0.01 / st.cycle_duration, along = stride * step, a = 20.0 * 3.14159265358979 / 180.0;
    ck_assert_double_eq_tol(d[0], 0.0, 1e-9);
    ck_assert_double_eq_tol(d[1], along * sin(a), 1e-4 * along);
    ck_assert_double_eq_tol(d[2], along * cos(a), 1e-4 * along);
    /* the state's speed is the same stride per cycle */
    ck_assert_double_eq_tol(st.root_speed, stride / st.cycle_duration, 1e-4 * st.root_speed);
    ck_assert_int_eq(sw_character_update_slope(ch, 0.01f, 20.0f), SW_OK);
    sw_character_root_motion(ch, d);
    ck_assert_double_eq_tol(d[2], along * cos(a), 1e-4 * along);
    sw_character_update(ch, 0.0f, 20.0f);
    sw_character_root_motion(ch, d);
    ck_assert(d[1] == 0.0f && d[2] == 0.0f);
    sw_character_set_phase(ch, 0.98f);
    sw_character_set_phase(ch, 0.02f);
    sw_character_root_motion(ch, d);
    ck_assert_double_eq_tol(d[2], stride * 0.04 * cos(a), 1e-3 * stride * 0.04);
    sw_character_advance_phase(ch, -0.1f);
    sw_character_root_motion(ch, d);
    ck_assert_double_eq_tol(d[2], -stride * 0.1 * cos(a), 1e-4 * stride * 0.1);
    ck_assert_int_eq(sw_character_root_motion(NULL, d), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_character_root_motion(ch, NULL), SW_ERROR_INVALID_ARGUMENT);
    sw_character_destroy(ch);
}
END_TEST

/* ---------------------------------------------------------------------------------------
 * Contacts
 * ------------------------------------------------------------------------------------- */

/* Played frame by frame over three cycles, each foot crosses one heel strike and one toe-off a
 * cycle, each in the frame where its stance flag turns on or off, alternating; the stance
 * weight is 1 on the ground and 0 in the air away from the events, within [0, 1] always; the
 * progress rises through each stance and swing. Played backward the same events come, the
 * other way. A step of more than a cycle crosses both. A walk without feet has no contacts. */
START_TEST(test_contacts) {
    float q[4 * 64], root[3];
    sw_character *ch = posed(fx.walk, 0.0f, 10.0f, q, root);
    sw_foot_contact c[2], before[2];
    ck_assert_int_eq(sw_character_contacts(ch, before), SW_OK);
    /* three cycles at 120 Hz to the nearest frame: no event lies within half a frame (0.4 % of
     * the cycle) of the start, phase 0, so none is counted twice or missed at the ends */
    sw_character_state st;
    sw_character_get_state(ch, &st);
    const int frames = (int)lround(3.0 * st.cycle_duration * 120.0);
    int strikes[2] = {0, 0}, offs[2] = {0, 0}, last[2] = {0, 0};
    for (int i = 0; i < frames; i++) {
        ck_assert_int_eq(sw_character_update(ch, 1.0f / 120.0f, 10.0f), SW_OK);
        ck_assert_int_eq(sw_character_contacts(ch, c), SW_OK);
        for (int f = 0; f < 2; f++) {
            ck_assert(c[f].weight >= 0.0f && c[f].weight <= 1.0f && c[f].progress >= 0.0f && c[f].progress < 1.0f);
            int struck = (c[f].events & SW_CONTACT_HEEL_STRIKE) != 0, off = (c[f].events & SW_CONTACT_TOE_OFF) != 0;
            ck_assert_msg(struck == (c[f].stance && !before[f].stance), "frame %d foot %d: a strike %d, stance %d -> %d", i,
                          f, struck, before[f].stance, c[f].stance);
            ck_assert_msg(off == (!c[f].stance && before[f].stance), "frame %d foot %d: a toe-off %d, stance %d -> %d", i,
                          f, off, before[f].stance, c[f].stance);
            if (struck || off) {
                ck_assert_msg(last[f] != (struck ? 1 : 2), "foot %d: two %s in a row", f, struck ? "strikes" : "toe-offs");
                last[f] = struck ? 1 : 2;
            }
            strikes[f] += struck;
            offs[f] += off;
            if (c[f].stance == before[f].stance) ck_assert(c[f].progress >= before[f].progress);
            if (c[f].progress > 0.25f && c[f].progress < 0.75f) ck_assert(c[f].weight == (c[f].stance ? 1.0f : 0.0f));
        }
        memcpy(before, c, sizeof c);
    }
    for (int f = 0; f < 2; f++) {
        ck_assert_msg(strikes[f] == 3 && offs[f] == 3, "foot %d: %d strikes and %d toe-offs in 3 cycles", f, strikes[f],
                      offs[f]);
    }
    /* backward */
    int back = 0;
    for (int i = 0; i < 130; i++) {
        ck_assert_int_eq(sw_character_advance_phase(ch, -1.0f / 130.0f), SW_OK);
        sw_character_contacts(ch, c);
        back += (c[0].events & SW_CONTACT_HEEL_STRIKE) != 0;
    }
    ck_assert_int_eq(back, 1);
    ck_assert_int_eq(sw_character_advance_phase(ch, 1.5f), SW_OK);
    sw_character_contacts(ch, c);
    ck_assert_uint_eq(c[0].events, SW_CONTACT_HEEL_STRIKE | SW_CONTACT_TOE_OFF);
    ck_assert_int_eq(sw_character_contacts(NULL, c), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_character_contacts(ch, NULL), SW_ERROR_INVALID_ARGUMENT);
    sw_character_destroy(ch);
    ch = posed(fx.bare, 0.0f, 10.0f, q, root);
    ck_assert_int_eq(sw_character_contacts(ch, c), SW_ERROR_INVALID_ARGUMENT);
    sw_character_destroy(ch);
}
END_TEST

/* ---------------------------------------------------------------------------------------
 * The gait lines the fit carries
 * ------------------------------------------------------------------------------------- */

/* Measured on the generated walks themselves: the belt speed (the toe joint's speed along the
 * belt while it stands, the median over the clip's frames where it is within 0.2 cm of its
 * lowest over the belt) times the clip's mean cycle (its true contacts), and where the walker's
 * hips stand over the belt (the belt runs through the origin: the ground under the root's mean
 * place is mean(root z) tan(slope) high). */
static void measured_gait(int person, double slope, double *stride, double *ground) {
    sw_bvh b;
    sw_gen_contacts truth;
    ck_assert_int_eq(sw_gen_walk(&fx.gen, person, slope, &b, &truth), SW_OK);
    sw_joint_world *w = NULL;
    ck_assert_int_eq(sw_fk_bvh(&b, &w), SW_OK);
    const int toe = fx.feet[0] + 1, J = fx.J;
    const double rise = tan(slope * 3.14159265358979 / 180.0);
    double low = INFINITY, *speed = malloc((size_t)b.frame_count * sizeof *speed), z = 0.0;
    for (int f = 0; f < b.frame_count; f++) {
        const float *p = w[(size_t)f * J + toe].position;
        low = fmin(low, (double)p[1] - rise * (double)p[2]);
        z += b.values[(size_t)f * fx.C + 2];
    }
    int n = 0;
    for (int f = 0; f + 1 < b.frame_count; f++) {
        const float *p = w[(size_t)f * J + toe].position, *q = w[(size_t)(f + 1) * J + toe].position;
        if ((double)p[1] - rise * (double)p[2] > low + 0.2) continue;
        double d[3] = {(double)q[0] - p[0], (double)q[1] - p[1], (double)q[2] - p[2]};
        speed[n++] = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) / b.frame_time;
    }
    for (int i = 1; i < n; i++) /* insertion sort for the median */
        for (int j = i; j > 0 && speed[j] < speed[j - 1]; j--) {
            double t = speed[j];
            speed[j] = speed[j - 1];
            speed[j - 1] = t;
        }
    double cycle = (double)(truth.frames[truth.count - 1] - truth.frames[0]) / (truth.count - 1) * b.frame_time;
    *stride = speed[n / 2] * cycle;
    *ground = z / b.frame_count * rise;
    free(speed);
    free(w);
    sw_gen_contacts_free(&truth);
    sw_bvh_free(&b);
}

/* The fit's stride line and ground curve against the walks' own: the least-squares line
 * through every (slope, measured stride) of the set, the same regression the fit runs on its
 * own measurement (each sample's ground speed times its representative cycle), agrees within
 * 1.5 % at 0, 10 and 20 degrees (a clip's cycles vary by 1-2 % and the fit takes one of them);
 * the ground within 0.5 cm (the fit measures it from the feet of one cycle, not the root's
 * mean: the hips surge a few cm along the belt through a cycle, 0.4 cm of height at 20). */
START_TEST(test_gait_lines_match_the_walks) {
    sw_model_gait g;
    ck_assert_int_eq(sw_model_get_gait(fx.model, 0, &g), SW_OK);
    double sx = 0, sy = 0, sxx = 0, sxy = 0, ground[3] = {0, 0, 0};
    int n = 0;
    for (int k = 0; k < 3; k++)
        for (int p = 0; p < fx.gen.people; p++) {
            double stride, z;
            measured_gait(p, slopes[k], &stride, &z);
            sx += slopes[k], sy += stride, sxx += slopes[k] * slopes[k], sxy += slopes[k] * stride, n++;
            ground[k] += z / fx.gen.people;
        }
    double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx), intercept = (sy - slope * sx) / n;
    for (int k = 0; k < 3; k++) {
        double s = slopes[k], fitted = g.stride_intercept + g.stride_slope * s, measured = intercept + slope * s;
        double curve = g.ground_linear * s + g.ground_square * s * s;
        fprintf(stderr, "feet gait at %2g deg: stride %.1f (measured %.1f), ground %.2f cm (measured %.2f)\n", s, fitted,
                measured, curve, ground[k]);
        ck_assert_msg(fabs(fitted - measured) < 0.015 * measured, "stride at %g: %g, measured %g", s, fitted, measured);
        ck_assert_msg(fabs(curve - ground[k]) < 0.5, "ground at %g: %g, measured %g", s, curve, ground[k]);
    }
}
END_TEST

Suite *sw_feet_suite(void) {
    Suite *s = suite_create("feet");
    TCase *tc = tcase_create("feet");
    tcase_add_unchecked_fixture(tc, fixture_setup, fixture_teardown);
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, test_weight_zero_returns_the_pose);
    tcase_add_test(tc, test_raised_ground_raises_feet_and_pelvis);
    tcase_add_test(tc, test_standing_foot_turns_to_the_normal);
    tcase_add_test(tc, test_ground_out_of_reach);
    tcase_add_test(tc, test_ground_above_the_pelvis);
    tcase_add_test(tc, test_bad_ground_keeps_the_pose);
    tcase_add_test(tc, test_bad_input_is_refused);
    tcase_add_test(tc, test_feet_must_be_legs);
    tcase_add_test(tc, test_standing_foot_is_held);
    tcase_add_test(tc, test_root_motion);
    tcase_add_test(tc, test_contacts);
    tcase_add_test(tc, test_gait_lines_match_the_walks);
    suite_add_tcase(s, tc);
    return s;
}
