/* Euler angles to quaternions and matrices, against products of elementary matrices. */
#include <math.h>
#include <stdlib.h>

#include <cglm/cglm.h>

#include "test_util.h"

Suite *sw_rotation_suite(void);

/* Elementary rotation about axis a by deg degrees, in double, row-major m[r][c]. */
static void elementary(int a, double deg, double m[3][3]) {
    double c = cos(deg * M_PI / 180.0), s = sin(deg * M_PI / 180.0);
    for (int r = 0; r < 3; r++)
        for (int k = 0; k < 3; k++) m[r][k] = r == k;
    int i = (a + 1) % 3, j = (a + 2) % 3; /* right-handed: i turns toward j */
    m[i][i] = c;
    m[i][j] = -s;
    m[j][i] = s;
    m[j][j] = c;
}

static void matmul(double a[3][3], double b[3][3], double out[3][3]) {
    double t[3][3];
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++) t[r][c] = a[r][0] * b[0][c] + a[r][1] * b[1][c] + a[r][2] * b[2][c];
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++) out[r][c] = t[r][c];
}

/* A BVH order "abc" means R = Ra * Rb * Rc. */
static void reference(const double xyz[3], sw_rotation_order order, double out[3][3]) {
    int axes[3];
    ck_assert_int_eq(sw_rotation_order_axes(order, axes), SW_OK);
    double e[3][3];
    elementary(axes[0], xyz[axes[0]], out);
    elementary(axes[1], xyz[axes[1]], e);
    matmul(out, e, out);
    elementary(axes[2], xyz[axes[2]], e);
    matmul(out, e, out);
}

/* Hand-worked: all three angles 90 deg, applied to v = (1, 2, 3). Rx(90): (x,y,z) -> (x,-z,y);
 * Ry(90): (x,y,z) -> (z,y,-x); Rz(90): (x,y,z) -> (-y,x,z); the last listed axis acts first. */
static const struct {
    sw_rotation_order order;
    float expected[3];
} hand[] = {
    {SW_ORDER_XYZ, {3, -2, 1}}, {SW_ORDER_XZY, {-2, 1, 3}}, {SW_ORDER_YXZ, {1, -3, 2}},
    {SW_ORDER_YZX, {2, 1, -3}}, {SW_ORDER_ZXY, {-1, 3, 2}}, {SW_ORDER_ZYX, {3, 2, -1}},
};

START_TEST(hand_worked_quarter_turns) {
    const float angles[3] = {90, 90, 90};
    versor q;
    sw_euler_to_quat(angles, hand[_i].order, q);
    vec3 v = {1, 2, 3}, out;
    glm_quat_rotatev(q, v, out);
    /* float quaternions of exact quarter turns: a few ulps of 3 */
    for (int k = 0; k < 3; k++) ck_assert_float_eq_tol(out[k], hand[_i].expected[k], 1e-5f);
}
END_TEST

START_TEST(matches_matrix_products) {
    /* Random angles over the whole circle: float rounding of the half-angle sines and three
     * quaternion products keep each matrix entry within ~1e-6 of the double reference. */
    srand(1234u + (unsigned)_i);
    for (int trial = 0; trial < 200; trial++) {
        double xyz[3];
        float xyzf[3];
        for (int k = 0; k < 3; k++) {
            xyzf[k] = (float)(rand() % 72000) / 100.0f - 360.0f;
            xyz[k] = xyzf[k];
        }
        double ref[3][3];
        reference(xyz, (sw_rotation_order)_i, ref);
        mat3 m;
        sw_euler_to_mat3(xyzf, (sw_rotation_order)_i, m);
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 3; c++) ck_assert_double_eq_tol(m[c][r], ref[r][c], 5e-6);
    }
}
END_TEST

START_TEST(single_axis_is_right_handed) {
    /* +90 about X turns +Y into +Z; about Y turns +Z into +X; about Z turns +X into +Y. */
    vec3 from[3] = {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}};
    vec3 to[3] = {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}};
    for (int a = 0; a < 3; a++) {
        float angles[3] = {0, 0, 0};
        angles[a] = 90;
        versor q;
        sw_euler_to_quat(angles, SW_ORDER_ZXY, q);
        vec3 v, out;
        glm_vec3_copy(from[a], v);
        glm_quat_rotatev(q, v, out);
        for (int k = 0; k < 3; k++) ck_assert_float_eq_tol(out[k], to[a][k], 1e-6f);
    }
}
END_TEST

START_TEST(non_finite_gives_identity) {
    const float bad[3] = {NAN, 10, INFINITY};
    versor q;
    sw_euler_to_quat(bad, SW_ORDER_XYZ, q);
    ck_assert_float_eq(q[0], 0.0f);
    ck_assert_float_eq(q[1], 0.0f);
    ck_assert_float_eq(q[2], 0.0f);
    ck_assert_float_eq(q[3], 1.0f);
}
END_TEST

START_TEST(names_and_bounds) {
    ck_assert_str_eq(sw_rotation_order_name(SW_ORDER_ZXY), "ZXY");
    ck_assert_str_eq(sw_rotation_order_name((sw_rotation_order)99), "?");
    int axes[3] = {7, 7, 7};
    ck_assert_int_eq(sw_rotation_order_axes((sw_rotation_order)-1, axes), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_rotation_order_axes(SW_ORDER_COUNT_, axes), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_rotation_order_axes(SW_ORDER_ZXY, NULL), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(axes[0], 7);
}
END_TEST

Suite *sw_rotation_suite(void) {
    Suite *s = suite_create("rotation");
    TCase *tc = tcase_create("euler");
    tcase_add_loop_test(tc, hand_worked_quarter_turns, 0, 6);
    tcase_add_loop_test(tc, matches_matrix_products, 0, SW_ORDER_COUNT_);
    tcase_add_test(tc, single_axis_is_right_handed);
    tcase_add_test(tc, non_finite_gives_identity);
    tcase_add_test(tc, names_and_bounds);
    suite_add_tcase(s, tc);
    return s;
}
