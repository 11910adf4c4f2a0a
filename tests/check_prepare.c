/* Channel preparation: the one angle rule (shared/angle.h) and its ties, unwrapping, branch
 * shifts, Euler decomposition for all six orders (also at gimbal lock), the generator's walks
 * passing through, and heading removal on CMU walks. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "angle.h"
#include "test_util.h"

Suite *sw_prepare_suite(void);

static double wrap180(double a) { return a - 360.0 * floor((a + 180.0) / 360.0); }

START_TEST(unwrap_crossing_180_repeatedly) {
    enum { N = 500 };
    double truth[N], v[N];
    for (int i = 0; i < N; i++) {
        truth[i] = 170.0 + 400.0 * sin(i * 0.05) + 2.0 * i; /* crosses +-180 many times */
        v[i] = wrap180(truth[i]);
    }
    sw_angles_unwrap(v, N, 1);
    double k = truth[0] - v[0]; /* a whole number of turns, the same for every frame */
    ck_assert_double_eq_tol(fmod(fabs(k), 360.0), 0.0, 1e-9);
    for (int i = 0; i < N; i++) {
        ck_assert_double_eq_tol(v[i] + k, truth[i], 1e-9);
        if (i) ck_assert(fabs(v[i] - v[i - 1]) <= 180.0);
    }
    /* strided */
    double s[6] = {170, 0, -170, 0, 175, 0};
    sw_angles_unwrap(s, 3, 2);
    ck_assert_double_eq_tol(s[2], 190.0, 1e-12);
    ck_assert_double_eq_tol(s[4], 175.0, 1e-12);
}
END_TEST

/* The rule shared by the fit and the runtime's binding: whole turns into (near - 180, near +
 * 180], a half turn ending at +180; every result the input plus an exact multiple of 360 (so
 * compared exactly); unwrapping twice gives what unwrapping once gave, ties included. */
START_TEST(angle_rule_and_ties) {
    const double d[][2] = {{180, 180},   {-180, 180},   {540, 180},      {-540, 180}, {179.5, 179.5},
                           {-179.5, -179.5}, {190, -170}, {-190, 170},   {0.25, 0.25}, {1e6, 1e6 - 2778.0 * 360.0}};
    for (size_t i = 0; i < sizeof d / sizeof d[0]; i++)
        ck_assert_msg(sw__angle_wrap(d[i][0]) == d[i][1], "wrap(%g) = %.17g, want %g", d[i][0], sw__angle_wrap(d[i][0]),
                      d[i][1]);
    ck_assert(sw__angle_near(10.0, 370.0) == 370.0);
    ck_assert(sw__angle_near(-170.0, 10.0) == 190.0); /* exactly half a turn below 10: up to 10 + 180 */
    ck_assert(sw__angle_near(190.0, 10.0) == 190.0);  /* exactly half a turn above: stays */
    ck_assert(!signbit(sw__angle_near(-0.0, 0.0)));   /* a -0 comes back as +0, as documented */

    /* half-turn jumps in a row: 0, 180, 0, -180 becomes 0, 180, 360, 540 */
    double v[4] = {0.0, 180.0, 0.0, -180.0}, again[4];
    sw__angles_unwrap(v, 4, 1);
    const double want[4] = {0.0, 180.0, 360.0, 540.0};
    for (int i = 0; i < 4; i++) ck_assert_msg(v[i] == want[i], "v[%d] = %g", i, v[i]);
    memcpy(again, v, sizeof v);
    sw__angles_unwrap(again, 4, 1);
    ck_assert(memcmp(again, v, sizeof v) == 0);
    /* the public unwrap is the same rule */
    double pub[4] = {0.0, 180.0, 0.0, -180.0};
    sw_angles_unwrap(pub, 4, 1);
    ck_assert(memcmp(pub, v, sizeof v) == 0);

    /* the branch: a mean of 190 is exactly a half turn above target 10, so it stays; against
     * target -350 it comes down one turn; a mean of -170 against 910 goes up three */
    double b[2] = {189.0, 191.0};
    sw__angles_to_branch(b, 2, 1, 10.0);
    ck_assert(b[0] == 189.0 && b[1] == 191.0);
    sw__angles_to_branch(b, 2, 1, -350.0);
    ck_assert(b[0] == -171.0 && b[1] == -169.0);
    sw__angles_to_branch(b, 2, 1, 190.0 + 720.0);
    ck_assert(b[0] == 909.0 && b[1] == 911.0);
}
END_TEST

static void rot_of(const double xyz[3], sw_rotation_order order, double m[3][3]) {
    sw_euler_to_rotation(xyz, order, m);
}

static double rot_diff(double a[3][3], double b[3][3]) {
    double d = 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) d = fmax(d, fabs(a[i][j] - b[i][j]));
    return d;
}

/* The decomposition gives back the rotation (not necessarily the angles) in every order, at
 * random angles and at and near gimbal lock (middle angle +-90); with `near` it gives the
 * angles themselves back where they are unique. The double matrix agrees with the runtime's
 * float quaternion helper too. */
START_TEST(euler_round_trip_all_orders) {
    sw_rotation_order order = (sw_rotation_order)_i;
    int axes[3];
    sw_rotation_order_axes(order, axes);
    srand(1234 + _i);
    for (int t = 0; t < 2000; t++) {
        double xyz[3], m[3][3], back[3], m2[3][3];
        for (int k = 0; k < 3; k++) xyz[k] = (rand() / (double)RAND_MAX - 0.5) * 360.0;
        if (t % 4 == 1) xyz[axes[1]] = (t % 8 < 4 ? 90.0 : -90.0); /* exactly locked */
        if (t % 4 == 2) xyz[axes[1]] = (t % 8 < 4 ? 90.0 : -90.0) - 1e-6 * (rand() % 100); /* near */
        rot_of(xyz, order, m);
        sw_rotation_to_euler((const double(*)[3])m, order, NULL, back);
        rot_of(back, order, m2);
        ck_assert_msg(rot_diff(m, m2) < 1e-12, "order %s t %d: %g", sw_rotation_order_name(order), t,
                      rot_diff(m, m2));
        ck_assert(back[axes[1]] >= -90.0 && back[axes[1]] <= 90.0);
        sw_rotation_to_euler((const double(*)[3])m, order, xyz, back);
        rot_of(back, order, m2);
        ck_assert(rot_diff(m, m2) < 1e-12);
        if (t % 4 == 0) /* away from the lock the angles nearest to the originals are them */
            for (int k = 0; k < 3; k++) ck_assert_double_eq_tol(back[k], xyz[k], 1e-8);
        if (t % 4 == 1) /* at the lock the third angle is kept from near */
            ck_assert_double_eq_tol(back[axes[2]], xyz[axes[2]], 1e-9);
        if (t < 50) {
            float f[3] = {(float)xyz[0], (float)xyz[1], (float)xyz[2]};
            float q[3][3];
            sw_euler_to_mat3(f, order, q);
            for (int i = 0; i < 3; i++)
                for (int j = 0; j < 3; j++) ck_assert_double_eq_tol(q[j][i], m[i][j], 1e-5); /* column-major */
        }
    }
}
END_TEST

/* A root with six channels and one child with three, for hand-made frames. */
static sw_skeleton tiny(sw_joint j[2]) {
    memset(j, 0, 2 * sizeof *j);
    strcpy(j[0].name, "root");
    j[0].parent = -1;
    j[0].channel_count = 6;
    const sw_channel_type rc[6] = {SW_CHANNEL_XPOSITION, SW_CHANNEL_YPOSITION, SW_CHANNEL_ZPOSITION,
                                   SW_CHANNEL_ZROTATION, SW_CHANNEL_YROTATION, SW_CHANNEL_XROTATION};
    memcpy(j[0].channels, rc, sizeof rc);
    strcpy(j[1].name, "child");
    j[1].parent = 0;
    j[1].offset[1] = 10;
    j[1].first_channel = 6;
    j[1].channel_count = 3;
    const sw_channel_type cc[3] = {SW_CHANNEL_ZROTATION, SW_CHANNEL_XROTATION, SW_CHANNEL_YROTATION};
    memcpy(j[1].channels, cc, sizeof cc);
    sw_skeleton s = {2, 9, j};
    return s;
}

START_TEST(branch_shift_to_the_reference) {
    sw_joint j[2];
    sw_skeleton s = tiny(j);
    enum { N = 20 };
    double in[N * 9], out[N * 9], ref[9] = {0};
    for (int f = 0; f < N; f++) {
        double *v = in + f * 9;
        memset(v, 0, 9 * sizeof *v);
        v[1] = 90;
        v[2] = f * 1.0; /* walks 1 unit per frame along +Z */
        v[6] = 350.0 + 5 * sin(f);
        v[7] = -170.0 - f; /* crosses -180 */
    }
    sw_cycle_travel tr;
    sw_error err;
    ck_assert_int_eq(sw_cycle_prepare(&s, in, N, 0.01, NULL, NULL, out, &tr, &err), SW_OK);
    double m6 = 0, m7 = 0;
    for (int f = 0; f < N; f++) {
        m6 += out[f * 9 + 6] / N;
        m7 += out[f * 9 + 7] / N;
        ck_assert_double_eq_tol(out[f * 9 + 6], in[f * 9 + 6] - 360.0, 1e-9);
        if (f) ck_assert(fabs(out[f * 9 + 7] - out[(f - 1) * 9 + 7]) < 180.0);
    }
    ck_assert(fabs(m6) <= 180.0 && fabs(m7) <= 180.0);
    ref[6] = 360.0; /* the reference's branch: back where it was */
    ck_assert_int_eq(sw_cycle_prepare(&s, in, N, 0.01, ref, NULL, out, &tr, &err), SW_OK);
    for (int f = 0; f < N; f++) ck_assert_double_eq_tol(out[f * 9 + 6], in[f * 9 + 6], 1e-9);
    /* the travel: 100 units/s along +Z, removed; heading 0 */
    ck_assert_double_eq_tol(tr.heading_deg, 0.0, 1e-9);
    ck_assert_double_eq_tol(tr.velocity[2], 100.0, 1e-9);
    ck_assert_double_eq_tol(tr.duration_s, 0.19, 1e-12);
    for (int f = 0; f < N; f++) ck_assert_double_eq_tol(out[f * 9 + 2], 0.0, 1e-9);
    /* in place works the same */
    memcpy(out, in, sizeof in);
    ck_assert_int_eq(sw_cycle_prepare(&s, out, N, 0.01, ref, NULL, out, &tr, &err), SW_OK);
    ck_assert_double_eq_tol(out[6], in[6], 1e-9);
    /* bad inputs */
    ck_assert_int_eq(sw_cycle_prepare(&s, in, 1, 0.01, NULL, NULL, out, &tr, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_cycle_prepare(&s, in, N, 0.0, NULL, NULL, out, &tr, &err), SW_ERROR_INVALID_ARGUMENT);
    in[5] = NAN;
    ck_assert_int_eq(sw_cycle_prepare(&s, in, N, 0.01, NULL, NULL, out, &tr, &err), SW_ERROR_INVALID_ARGUMENT);
    in[5] = 0;
    j[0].channel_count = 3; /* a root without rotations */
    j[1].first_channel = 3;
    s.channel_count = 6;
    ck_assert_int_eq(sw_cycle_prepare(&s, in, N, 0.01, NULL, NULL, out, &tr, &err), SW_ERROR_INVALID_ARGUMENT);
}
END_TEST

/* A generated walk (treadmill, facing +Z) comes through unchanged but for the stated
 * subtraction on the root's x and z. Tolerance 1e-6: the heading found from the belt is of
 * the order of double rounding (1e-12 deg), so only rounding separates output from input. */
START_TEST(generator_walk_passes_through) {
    static const double slope[] = {-10, 0, 20};
    sw_gen_desc d;
    memset(&d, 0, sizeof d);
    d.duration_s = 5;
    sw_bvh b;
    ck_assert_int_eq(sw_gen_walk(&d, _i, slope[_i], &b, NULL), SW_OK);
    sw_gait g;
    sw_error err;
    ck_assert_msg(sw_gait_find(&b, NULL, &g, &err) == SW_OK, "%s", err.message);
    int c0 = g.contacts[1], c1 = g.contacts[2], n = c1 - c0 + 1;
    const double *in = b.values + (size_t)c0 * 66;
    double *out = malloc((size_t)n * 66 * sizeof *out);
    sw_cycle_travel tr;
    ck_assert_msg(sw_cycle_prepare(&b.skeleton, in, n, b.frame_time, NULL, NULL, out, &tr, &err) == SW_OK, "%s",
                  err.message);
    ck_assert_int_eq(tr.treadmill, 1);
    ck_assert(fabs(tr.heading_deg) < 1e-9);
    ck_assert(tr.ground_speed > 50.0 && tr.ground_speed < 250.0); /* the belt, cm/s */
    for (int f = 0; f < n; f++) {
        const double *a = in + (size_t)f * 66, *o = out + (size_t)f * 66;
        double t = f * b.frame_time;
        ck_assert_double_eq_tol(o[0], a[0] - tr.velocity[0] * t - tr.offset[0], 1e-6);
        ck_assert_double_eq_tol(o[1], a[1], 1e-6);
        ck_assert_double_eq_tol(o[2], a[2] - tr.velocity[2] * t - tr.offset[2], 1e-6);
        for (int c = 3; c < 66; c++) ck_assert_double_eq_tol(o[c], a[c], 1e-6);
    }
    free(out);
    sw_gait_free(&g);
    sw_bvh_free(&b);
}
END_TEST

/* A CMU walk's representative cycle: after preparation the root has no mean travel, the body
 * faces +Z (the left-minus-right thigh vector lies along +X within 5 deg on average: pelvis
 * rotation swings it by a few degrees within the cycle), and every joint keeps its position
 * relative to the root up to the one turn about the vertical (1e-3 cm: float FK of ~100 cm). */
START_TEST(cmu_heading_removed) {
    const char *name = sw_test_cmu_walks[_i];
    char path[1024];
    if (!sw_test_cmu_path(name, path, sizeof path)) {
        sw_test_skip("prepare on CMU files", "../shared/data/cmu is absent");
        return;
    }
    sw_bvh b;
    sw_error err;
    ck_assert_int_eq(sw_bvh_read_file(path, NULL, &b, &err), SW_OK);
    sw_gait g;
    ck_assert_int_eq(sw_gait_find(&b, NULL, &g, &err), SW_OK);
    int rep;
    ck_assert_int_eq(sw_gait_representative(&b, &g, NULL, &rep, &err), SW_OK);
    int c0 = g.contacts[rep], n = g.contacts[rep + 1] - c0 + 1, nc = b.skeleton.channel_count;
    int nj = b.skeleton.joint_count;
    sw_bvh in, out;
    ck_assert_int_eq(sw_bvh_create(&b.skeleton, n, b.frame_time, &in), SW_OK);
    ck_assert_int_eq(sw_bvh_create(&b.skeleton, n, b.frame_time, &out), SW_OK);
    memcpy(in.values, b.values + (size_t)c0 * (size_t)nc, (size_t)n * (size_t)nc * sizeof *in.values);
    sw_cycle_travel tr;
    ck_assert_int_eq(sw_cycle_prepare(&b.skeleton, in.values, n, b.frame_time, NULL, NULL, out.values, &tr, &err),
                     SW_OK);
    ck_assert_int_eq(tr.treadmill, 0);
    double speed = hypot(tr.velocity[0], tr.velocity[2]);
    ck_assert_msg(speed > 70 && speed < 200, "%s: speed %.1f cm/s", name, speed);
    ck_assert(fabs(tr.velocity[0]) < 1e-6); /* all of the travel is along the heading */
    const double *o0 = out.values, *o1 = out.values + (size_t)(n - 1) * (size_t)nc;
    ck_assert_double_eq_tol((o1[0] - o0[0]) / tr.duration_s, 0.0, 1e-9);
    ck_assert_double_eq_tol((o1[2] - o0[2]) / tr.duration_s, 0.0, 1e-9);
    sw_joint_world *wi, *wo;
    ck_assert_int_eq(sw_fk_bvh(&in, &wi), SW_OK);
    ck_assert_int_eq(sw_fk_bvh(&out, &wo), SW_OK);
    int rt = sw_skeleton_find_joint(&b.skeleton, "rThigh"), lt = sw_skeleton_find_joint(&b.skeleton, "lThigh");
    double h = tr.heading_deg * M_PI / 180, ch = cos(h), sh = sin(h), facing = 0, worst = 0;
    for (int f = 0; f < n; f++) {
        const sw_joint_world *a = wi + (size_t)f * nj, *o = wo + (size_t)f * nj;
        facing += atan2(o[lt].position[2] - o[rt].position[2], o[lt].position[0] - o[rt].position[0]) / n;
        for (int j = 1; j < nj; j++) {
            double rx = a[j].position[0] - a[0].position[0], ry = a[j].position[1] - a[0].position[1],
                   rz = a[j].position[2] - a[0].position[2];
            double ex = ch * rx - sh * rz, ez = sh * rx + ch * rz;
            double d = fmax(fabs(ex - (o[j].position[0] - o[0].position[0])),
                            fmax(fabs(ry - (o[j].position[1] - o[0].position[1])),
                                 fabs(ez - (o[j].position[2] - o[0].position[2]))));
            if (d > worst) worst = d;
        }
    }
    ck_assert_msg(worst < 1e-3, "%s: relative positions moved by %g cm", name, worst);
    ck_assert_msg(fabs(facing) * 180 / M_PI < 5.0, "%s: hips at %.2f deg from X", name, facing * 180 / M_PI);
    fprintf(stderr, "prepare: %s: heading %.1f deg, %.1f cm/s, hips %.2f deg from X, FK %.1e cm\n", name,
            tr.heading_deg, speed, facing * 180 / M_PI, worst);
    free(wi);
    free(wo);
    sw_bvh_free(&in);
    sw_bvh_free(&out);
    sw_gait_free(&g);
    sw_bvh_free(&b);
}
END_TEST

Suite *sw_prepare_suite(void) {
    Suite *s = suite_create("prepare");
    TCase *tc = tcase_create("angles");
    tcase_add_test(tc, angle_rule_and_ties);
    tcase_add_test(tc, unwrap_crossing_180_repeatedly);
    tcase_add_loop_test(tc, euler_round_trip_all_orders, 0, SW_ORDER_COUNT_);
    tcase_add_test(tc, branch_shift_to_the_reference);
    suite_add_tcase(s, tc);
    TCase *gen = tcase_create("generator");
    tcase_add_loop_test(gen, generator_walk_passes_through, 0, 3);
    suite_add_tcase(s, gen);
    TCase *cmu = tcase_create("cmu");
    tcase_set_tags(cmu, SW_TEST_CMU_TAG);
    tcase_add_loop_test(cmu, cmu_heading_removed, 0, 10);
    suite_add_tcase(s, cmu);
    return s;
}
