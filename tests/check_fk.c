/* Forward kinematics: hand-computed poses for every rotation order, 6-channel joints, chains,
 * and the real CMU captures (hip height, feet on the floor in stance). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <cglm/cglm.h>

#include "test_util.h"

Suite *sw_fk_suite(void);

/* Root with `root_channels`, one child at `offset` with rotation order `order` and an End
 * Site at end. */
static sw_skeleton two_joints(const sw_channel_type *root_channels, int root_count,
                              sw_rotation_order order, const double offset[3], const double end[3]) {
    static sw_joint joints[2];
    memset(joints, 0, sizeof joints);
    strcpy(joints[0].name, "root");
    joints[0].parent = -1;
    joints[0].channel_count = root_count;
    if (root_count) memcpy(joints[0].channels, root_channels, (size_t)root_count * sizeof *root_channels);
    strcpy(joints[1].name, "child");
    joints[1].parent = 0;
    memcpy(joints[1].offset, offset, sizeof joints[1].offset);
    joints[1].first_channel = root_count;
    joints[1].channel_count = 3;
    int axes[3];
    sw_rotation_order_axes(order, axes);
    for (int k = 0; k < 3; k++) joints[1].channels[k] = (sw_channel_type)(SW_CHANNEL_XROTATION + axes[k]);
    joints[1].has_end_site = 1;
    memcpy(joints[1].end_site, end, sizeof joints[1].end_site);
    sw_skeleton s = {2, root_count + 3, joints};
    return s;
}

/* The child's rotation is 90 deg about each axis (channel values in the child's listed order,
 * so the frame layout itself is exercised); its End Site at (1, 2, 3) must land where the
 * hand-worked rotation puts it (see check_rotation.c for the derivation). */
static const struct {
    sw_rotation_order order;
    float end[3];
} hand[] = {
    {SW_ORDER_XYZ, {3, -2, 1}}, {SW_ORDER_XZY, {-2, 1, 3}}, {SW_ORDER_YXZ, {1, -3, 2}},
    {SW_ORDER_YZX, {2, 1, -3}}, {SW_ORDER_ZXY, {-1, 3, 2}}, {SW_ORDER_ZYX, {3, 2, -1}},
};

START_TEST(each_order_hand_computed) {
    const double offset[3] = {0, 10, 0}, end[3] = {1, 2, 3};
    sw_skeleton s = two_joints(NULL, 0, hand[_i].order, offset, end);
    const double frame[3] = {90, 90, 90};
    sw_joint_world w[2];
    ck_assert_int_eq(sw_fk_frame(&s, frame, w), SW_OK);
    for (int k = 0; k < 3; k++) {
        ck_assert_float_eq_tol(w[1].position[k], (float)offset[k], 1e-5f);
        /* quarter turns in float: a few ulps of 10 */
        ck_assert_float_eq_tol(w[1].end_site[k], (float)offset[k] + hand[_i].end[k], 1e-5f);
    }
}
END_TEST

START_TEST(joint_position_channels_replace_offset) {
    /* Blender's and assimp's reading: a joint's position channels are its translation in the
     * parent's frame, replacing OFFSET (a component without a channel keeps OFFSET's).
     * Root at (0, 100, 0) turned 90 deg about Z (x -> y, y -> -x). The leg's OFFSET (0, -40, 0)
     * is replaced by its channels (3, -30, 5): turned, (30, 3, 5), so the leg is at
     * (30, 103, 5) (adding them to OFFSET would give (70, 103, 5)); its End Site (0, -20, 0)
     * turned is (20, 0, 0), at (50, 103, 5). The foot has one channel, Xposition 9, and
     * OFFSET (1, -2, 3): its translation is (9, -2, 3), turned (2, 9, 3), at (32, 112, 8). */
    static sw_joint j[3];
    memset(j, 0, sizeof j);
    const sw_channel_type six[6] = {SW_CHANNEL_XPOSITION, SW_CHANNEL_YPOSITION, SW_CHANNEL_ZPOSITION,
                                    SW_CHANNEL_ZROTATION, SW_CHANNEL_XROTATION, SW_CHANNEL_YROTATION};
    strcpy(j[0].name, "Hips");
    j[0].parent = -1;
    j[0].offset[1] = 50; /* replaced by Yposition as well */
    strcpy(j[1].name, "Leg");
    j[1].parent = 0;
    j[1].offset[1] = -40;
    j[1].first_channel = 6;
    j[1].has_end_site = 1;
    j[1].end_site[1] = -20;
    for (int i = 0; i < 2; i++) {
        j[i].channel_count = 6;
        memcpy(j[i].channels, six, sizeof six);
    }
    strcpy(j[2].name, "Foot");
    j[2].parent = 1;
    j[2].offset[0] = 1, j[2].offset[1] = -2, j[2].offset[2] = 3;
    j[2].first_channel = 12;
    j[2].channel_count = 1;
    j[2].channels[0] = SW_CHANNEL_XPOSITION;
    sw_skeleton s = {3, 13, j};
    const double frame[13] = {0, 100, 0, 90, 0, 0, 3, -30, 5, 0, 0, 0, 9};
    sw_joint_world w[3];
    ck_assert_int_eq(sw_fk_frame(&s, frame, w), SW_OK);
    const float want[4][3] = {{0, 100, 0}, {30, 103, 5}, {50, 103, 5}, {32, 112, 8}};
    const float *got[4] = {w[0].position, w[1].position, w[1].end_site, w[2].position};
    for (int p = 0; p < 4; p++)
        for (int k = 0; k < 3; k++) ck_assert_float_eq_tol(got[p][k], want[p][k], 1e-4f);
}
END_TEST

START_TEST(six_channel_root_any_position) {
    /* Root: translation channels mixed in between rotations, as BVH allows. The translation
     * applies whatever its place in the list; the rotations compose in listed order. Root at
     * (10, 20, 30) turned 90 deg about Z: the child's offset (0, 10, 0) becomes (-10, 0, 0). */
    const sw_channel_type channels[6] = {SW_CHANNEL_ZROTATION, SW_CHANNEL_XPOSITION, SW_CHANNEL_YPOSITION,
                                         SW_CHANNEL_XROTATION, SW_CHANNEL_ZPOSITION, SW_CHANNEL_YROTATION};
    const double offset[3] = {0, 10, 0}, end[3] = {0, 0, 5};
    sw_skeleton s = two_joints(channels, 6, SW_ORDER_ZXY, offset, end);
    s.joints[0].offset[1] = 7; /* replaced by the Yposition channel, not added to it */
    const double frame[9] = {90, 10, 20, 0, 30, 0, 0, 0, 0};
    sw_joint_world w[2];
    ck_assert_int_eq(sw_fk_frame(&s, frame, w), SW_OK);
    const float root[3] = {10, 20, 30}, child[3] = {0, 20, 30}, tip[3] = {0, 20, 35};
    for (int k = 0; k < 3; k++) {
        ck_assert_float_eq_tol(w[0].position[k], root[k], 1e-5f);
        ck_assert_float_eq_tol(w[1].position[k], child[k], 1e-5f);
        ck_assert_float_eq_tol(w[1].end_site[k], tip[k], 1e-5f);
    }
}
END_TEST

/* n joints in a chain, each below the last at (0, length, 0) with one Xrotation channel. */
static sw_skeleton x_chain(sw_joint *j, int n, double length) {
    memset(j, 0, (size_t)n * sizeof *j);
    for (int i = 0; i < n; i++) {
        snprintf(j[i].name, sizeof j[i].name, "j%d", i);
        j[i].parent = i - 1;
        j[i].channel_count = 1;
        j[i].channels[0] = SW_CHANNEL_XROTATION;
        j[i].first_channel = i;
        if (i) j[i].offset[1] = length;
    }
    return (sw_skeleton){n, n, j};
}

START_TEST(rotations_compose_down_a_chain) {
    /* Three joints, each turned 30 deg about X: the last one's world rotation is 90 deg about
     * X, and the chain's points follow the accumulated angles 30, 60. */
    sw_joint j[3];
    sw_skeleton s = x_chain(j, 3, 10);
    const double frame[3] = {30, 30, 30};
    sw_joint_world w[3];
    ck_assert_int_eq(sw_fk_frame(&s, frame, w), SW_OK);
    /* j1 = Rx(30) (0,10,0) = (0, 10 cos30, 10 sin30); j2 = j1 + Rx(60) (0,10,0) */
    double c30 = cos(M_PI / 6), s30 = sin(M_PI / 6), c60 = cos(M_PI / 3), s60 = sin(M_PI / 3);
    ck_assert_float_eq_tol(w[1].position[1], (float)(10 * c30), 1e-5f);
    ck_assert_float_eq_tol(w[1].position[2], (float)(10 * s30), 1e-5f);
    ck_assert_float_eq_tol(w[2].position[1], (float)(10 * c30 + 10 * c60), 1e-5f);
    ck_assert_float_eq_tol(w[2].position[2], (float)(10 * s30 + 10 * s60), 1e-5f);
    versor expected;
    glm_quatv(expected, (float)(M_PI / 2), (vec3){1, 0, 0});
    for (int k = 0; k < 4; k++) ck_assert_float_eq_tol(w[2].rotation[k], expected[k], 1e-6f);
}
END_TEST

START_TEST(long_chain_past_the_kept_joints) {
    /* 300 joints in a chain, each turned 1.2 deg about X with a unit offset: joint n's world
     * rotation is Rx(1.2 (n + 1)) and its position sum_{k=1..n} Rx(1.2 k) (0, 1, 0). sw_fk_frame
     * keeps 128 joints' double placements and places the rest down their chains, which must
     * give the same numbers. Positions reach about 48: their float rounding is 4e-6, the double
     * sum's error far smaller, so 1e-4 has room and still catches a joint placed one link off
     * (about 1 unit). The rotation of joint 299 is a whole turn: the quaternion -1, returned
     * with w >= 0 as (0, 0, 0, 1). */
    enum { N = 300 };
    sw_joint *j = calloc(N, sizeof *j);
    double *frame = malloc(N * sizeof *frame);
    sw_joint_world *w = malloc(N * sizeof *w);
    ck_assert(j && frame && w);
    sw_skeleton s = x_chain(j, N, 1);
    for (int i = 0; i < N; i++) frame[i] = 1.2;
    ck_assert_int_eq(sw_fk_frame(&s, frame, w), SW_OK);
    double y = 0.0, z = 0.0;
    for (int n = 1; n < N; n++) {
        y += cos(1.2 * n * M_PI / 180);
        z += sin(1.2 * n * M_PI / 180);
        ck_assert_msg(fabs(w[n].position[1] - y) < 1e-4 && fabs(w[n].position[2] - z) < 1e-4,
                      "joint %d at (%g, %g), want (%g, %g)", n, w[n].position[1], w[n].position[2], y, z);
    }
    const float third[4] = {(float)sin(M_PI / 3), 0, 0, 0.5f}, whole[4] = {0, 0, 0, 1};
    for (int k = 0; k < 4; k++) {
        ck_assert_float_eq_tol(w[99].rotation[k], third[k], 1e-6f); /* 120 deg */
        ck_assert_float_eq_tol(w[299].rotation[k], whole[k], 1e-6f);
    }
    free(j);
    free(frame);
    free(w);
}
END_TEST

START_TEST(rejects_malformed_skeletons) {
    sw_joint j[2];
    memset(j, 0, sizeof j);
    j[0].parent = -1;
    j[1].parent = 1; /* its own parent: parents must come first */
    sw_skeleton s = {2, 0, j};
    double frame[1] = {0};
    sw_joint_world w[2];
    ck_assert_int_eq(sw_fk_frame(&s, frame, w), SW_ERROR_INVALID_ARGUMENT);
    j[1].parent = 0;
    j[1].channel_count = 7;
    ck_assert_int_eq(sw_fk_frame(&s, frame, w), SW_ERROR_INVALID_ARGUMENT);
    j[1].channel_count = 0;
    ck_assert_int_eq(sw_fk_frame(&s, frame, w), SW_OK);
    ck_assert_int_eq(sw_fk_frame(NULL, frame, w), SW_ERROR_INVALID_ARGUMENT);
    sw_joint_world *all = (sw_joint_world *)&j; /* must be reset to NULL on failure */
    ck_assert_int_eq(sw_fk_bvh(NULL, &all), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_ptr_null(all);
}
END_TEST

/* --- the real captures -------------------------------------------------------------------- */

static int load_cmu(const char *name, sw_bvh *bvh, sw_joint_world **w) {
    char path[1024];
    if (!sw_test_cmu_path(name, path, sizeof path)) {
        sw_test_skip("fk on CMU files", "../shared/data/cmu is absent");
        return 0;
    }
    sw_error err;
    ck_assert_msg(sw_bvh_read_file(path, NULL, bvh, &err) == SW_OK, "%s: %s", path, err.message);
    ck_assert_int_eq(sw_fk_bvh(bvh, w), SW_OK);
    return 1;
}

static int cmp_double(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

START_TEST(cmu_hip_height_and_feet_on_floor) {
    sw_bvh bvh;
    sw_joint_world *w;
    const char *name = sw_test_cmu_walks[_i];
    if (!load_cmu(name, &bvh, &w)) return;
    const sw_skeleton *s = &bvh.skeleton;
    int nj = s->joint_count, r = sw_skeleton_find_joint(s, "rFoot"), l = sw_skeleton_find_joint(s, "lFoot");
    ck_assert(r > 0 && l > 0);

    /* Frame 0 is the calibration T-pose, standing: the hip about 84 cm up (the README) and
     * both toe tips (the feet's End Sites) on the floor. The whole leg chain (four rotations
     * and offsets) lies between the two, so a wrong order or sign would put the toes tens of
     * cm off. 4 cm allows for the retargeting's shoe and foot pitch. */
    if (_i == 0) ck_assert_msg(fabs(w[0].position[1] - 84.0) < 0.01, "35_01 T-pose hip %.3f", w[0].position[1]);
    for (int foot = 0; foot < 2; foot++) {
        float toe = w[foot ? l : r].end_site[1];
        ck_assert_msg(toe > -0.5 && toe < 4.0, "%s T-pose toe height %.2f", name, toe);
    }

    /* Walking: the lower of the two feet (foot joint or toe tip) is the stance foot, always on
     * a flat floor. Its height stays in one narrow band: 90 % of frames within 4 cm (heel
     * strike and toe-off move it by a few cm), and the band's middle within 10 cm of y = 0. */
    double *low = malloc((size_t)bvh.frame_count * sizeof *low), hip = 0;
    int n = 0;
    for (int f = 1; f < bvh.frame_count; f++, n++) {
        const sw_joint_world *wf = w + (size_t)f * (size_t)nj;
        const float y[4] = {wf[r].position[1], wf[r].end_site[1], wf[l].position[1], wf[l].end_site[1]};
        low[n] = y[0];
        for (int k = 1; k < 4; k++)
            if (y[k] < low[n]) low[n] = y[k];
        hip += wf[0].position[1];
    }
    qsort(low, (size_t)n, sizeof *low, cmp_double);
    double p5 = low[n / 20], p50 = low[n / 2], p95 = low[n * 19 / 20];
    ck_assert_msg(p95 - p5 < 4.0, "%s: stance foot height spread %.2f..%.2f", name, p5, p95);
    ck_assert_msg(p50 > 0.0 && p50 < 10.0, "%s: stance foot median height %.2f", name, p50);
    /* walking lowers the hip a little below standing */
    hip /= n;
    ck_assert_msg(hip > 78.0 && hip < w[0].position[1] + 1.0, "%s: walking hip height %.2f", name, hip);
    free(low);
    free(w);
    sw_bvh_free(&bvh);
}
END_TEST

Suite *sw_fk_suite(void) {
    Suite *s = suite_create("fk");
    TCase *tc = tcase_create("hand");
    tcase_add_loop_test(tc, each_order_hand_computed, 0, 6);
    tcase_add_test(tc, six_channel_root_any_position);
    tcase_add_test(tc, joint_position_channels_replace_offset);
    tcase_add_test(tc, rotations_compose_down_a_chain);
    tcase_add_test(tc, long_chain_past_the_kept_joints);
    tcase_add_test(tc, rejects_malformed_skeletons);
    suite_add_tcase(s, tc);
    TCase *cmu = tcase_create("cmu");
    tcase_set_tags(cmu, SW_TEST_CMU_TAG);
    tcase_add_loop_test(cmu, cmu_hip_height_and_feet_on_floor, 0, 10);
    suite_add_tcase(s, cmu);
    return s;
}
