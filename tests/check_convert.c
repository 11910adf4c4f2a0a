/* BVH as Blender writes it (tests/data/blender, made by make_fixtures.py there from the
 * generator's walk): position channels on every joint read as Blender and assimp read them,
 * the up axis detected and changed, and the conversions of slopewalk/offline/convert.h and
 * `slopewalk convert`, each checked by forward kinematics against the walk it came from. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"

Suite *sw_convert_suite(void);

#define FIXTURE(name) SW_TEST_DATA_DIR "/blender/" name

/* The walk the fixtures were made from: `slopewalk gen --people 1 --slopes 0 --duration 3.5
 * --fps 30`, person 0 at level (the generator is a pure function of its desc). */
static void source_walk(sw_bvh *out) {
    sw_gen_desc desc = {0};
    desc.people = 1;
    desc.duration_s = 3.5;
    desc.fps = 30.0;
    ck_assert_int_eq(sw_gen_walk(&desc, 0, 0.0, out, NULL), SW_OK);
}

static void read_fixture(const char *path, sw_bvh *out) {
    sw_error err;
    ck_assert_msg(sw_bvh_read_file(path, NULL, out, &err) == SW_OK, "%s: %s", path, err.message);
}

/* The largest distance, over every frame and joint, between turn x (a's joint positions) x
 * scale and b's (turn NULL: none). Both clips have the same frames and joints. */
static double max_fk_distance(const sw_bvh *a, const sw_bvh *b, const double turn[3][3], double scale) {
    ck_assert_int_eq(a->frame_count, b->frame_count);
    ck_assert_int_eq(a->skeleton.joint_count, b->skeleton.joint_count);
    sw_joint_world *wa, *wb;
    ck_assert_int_eq(sw_fk_bvh(a, &wa), SW_OK);
    ck_assert_int_eq(sw_fk_bvh(b, &wb), SW_OK);
    double worst = 0.0;
    size_t n = (size_t)a->frame_count * (size_t)a->skeleton.joint_count;
    for (size_t i = 0; i < n; i++) {
        double p[3], d = 0.0;
        for (int k = 0; k < 3; k++) p[k] = wa[i].position[k];
        for (int k = 0; k < 3; k++) {
            double q = turn ? turn[k][0] * p[0] + turn[k][1] * p[1] + turn[k][2] * p[2] : p[k];
            double e = q * scale - wb[i].position[k];
            d += e * e;
        }
        if (sqrt(d) > worst) worst = sqrt(d);
    }
    free(wa);
    free(wb);
    return worst;
}

/* Z up -> Y up, (x, y, z) -> (x, z, -y); its transpose goes back. */
static const double z_to_y[3][3] = {{1, 0, 0}, {0, 0, 1}, {0, -1, 0}};
static const double y_to_z[3][3] = {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}};

/* The fixture's rounding: angles and lengths written "%.6f" (5e-7 each) move a joint by at
 * most ~1e-5 cm down a 150 cm chain; the fixture's 30.0003 fps is the frame time's rounding.
 * 1e-3 cm leaves room for float FK (ulp 1.5e-5 at 200 cm) and is 4-5 orders below the bone
 * lengths an OFFSET/position mix-up moves a joint by. */
#define FIXTURE_TOLERANCE 1e-3

START_TEST(per_joint_positions_give_the_source_pose) {
    /* Every joint has 6 channels, the position channels holding its translation (= OFFSET):
     * read as Blender and assimp read them (they replace OFFSET), the joints are where the
     * source walk puts them; added to OFFSET they would be a bone length off (the knee by
     * the thigh, 43 cm, the foot by thigh + shin). */
    sw_bvh src, fix;
    source_walk(&src);
    read_fixture(FIXTURE("positions.bvh"), &fix);
    ck_assert_int_eq(fix.skeleton.channel_count, 6 * fix.skeleton.joint_count);
    double d = max_fk_distance(&src, &fix, NULL, 1.0);
    ck_assert_msg(d < FIXTURE_TOLERANCE, "per-joint positions: a joint %.3g cm from the source's", d);
    sw_bvh_free(&src);
    sw_bvh_free(&fix);
}
END_TEST

START_TEST(per_joint_positions_survive_the_writer) {
    /* Written with 17 digits and read back, the clip is the same numbers, so the same pose. */
    sw_bvh fix, back;
    read_fixture(FIXTURE("positions.bvh"), &fix);
    char dir[256], path[300];
    sw_test_temp_dir(dir, sizeof dir);
    snprintf(path, sizeof path, "%s/round.bvh", dir);
    sw_bvh_write_options wo = {17};
    sw_error err;
    ck_assert_int_eq(sw_bvh_write_file(&fix, path, &wo, &err), SW_OK);
    read_fixture(path, &back);
    size_t n = (size_t)fix.frame_count * (size_t)fix.skeleton.channel_count;
    ck_assert_int_eq(memcmp(fix.values, back.values, n * sizeof *fix.values), 0);
    ck_assert_double_eq(max_fk_distance(&fix, &back, NULL, 1.0), 0.0);
    sw_bvh_free(&fix);
    sw_bvh_free(&back);
    sw_test_remove_dir(dir);
}
END_TEST

/* ---- assimp, a reader we did not write ------------------------------------------------- */

typedef struct assimp_keys {
    int frames, joints;
    double *pos, *rot; /* [joint][frame][3] and [joint][frame][4] (x, y, z, w) */
} assimp_keys;

/* Parses `assimp dump --xml`'s animation: per <NodeAnim node="NAME">, its position keys
 * (x y z) and rotation keys (x y z w), one key per BVH frame. */
static int parse_assxml(FILE *in, const sw_skeleton *s, assimp_keys *k) {
    char line[512];
    int joint = -1, mode = 0, key = 0; /* mode 1: position keys, 2: rotation keys */
    while (fgets(line, sizeof line, in)) {
        const char *p = line + strspn(line, " \t");
        char name[SW_NAME_MAX];
        if (sscanf(p, "<NodeAnim node=\"%63[^\"]\">", name) == 1) {
            joint = sw_skeleton_find_joint(s, name);
            mode = 0;
        } else if (strncmp(p, "</NodeAnim>", 11) == 0) {
            joint = -1;
        } else if (strncmp(p, "<PositionKeyList", 16) == 0) {
            mode = 1, key = 0;
        } else if (strncmp(p, "<RotationKeyList", 16) == 0) {
            mode = 2, key = 0;
        } else if (strncmp(p, "<ScalingKeyList", 15) == 0) {
            mode = 0;
        } else if (joint >= 0 && mode && (isdigit((unsigned char)*p) || *p == '-') && key < k->frames) {
            double v[4];
            size_t at = (size_t)joint * (size_t)k->frames + (size_t)key++;
            if (mode == 1 && sscanf(p, "%lf %lf %lf", &v[0], &v[1], &v[2]) == 3) memcpy(k->pos + 3 * at, v, 3 * sizeof *v);
            else if (mode == 2 && sscanf(p, "%lf %lf %lf %lf", &v[0], &v[1], &v[2], &v[3]) == 4)
                memcpy(k->rot + 4 * at, v, 4 * sizeof *v);
            else return 0;
        }
    }
    return 1;
}

static void quat_mul(const double a[4], const double b[4], double out[4]) {
    double r[4] = {a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
                   a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
                   a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
                   a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2]};
    memcpy(out, r, sizeof r);
}

static void quat_rotate(const double q[4], const double v[3], double out[3]) {
    double t[3] = {2 * (q[1] * v[2] - q[2] * v[1]), 2 * (q[2] * v[0] - q[0] * v[2]), 2 * (q[0] * v[1] - q[1] * v[0])};
    out[0] = v[0] + q[3] * t[0] + (q[1] * t[2] - q[2] * t[1]);
    out[1] = v[1] + q[3] * t[1] + (q[2] * t[0] - q[0] * t[2]);
    out[2] = v[2] + q[3] * t[2] + (q[0] * t[1] - q[1] * t[0]);
}

START_TEST(per_joint_positions_match_assimp) {
    /* assimp 5.2 takes a 6-channel joint's position channels as its translation keys and its
     * rotation channels, composed in listed order, as its rotation keys. Chaining those keys
     * (world = parent world x translation x rotation) places every joint of every frame where
     * sw_fk_frame does. assimp's XML prints 6 decimals: keys within 5e-7 (positions, cm) and
     * 5e-7 (quaternion components, ~1e-6 rad), which move a joint at most ~1e-3 cm down the
     * 8-joint, 150 cm chains; the test allows 5e-3 cm. */
    if (system("command -v assimp >/dev/null 2>&1") != 0) {
        sw_test_skip("per_joint_positions_match_assimp", "assimp (Debian's assimp-utils) is not installed");
        return;
    }
    char dir[256], cmd[1024], xml[300];
    sw_test_temp_dir(dir, sizeof dir);
    snprintf(xml, sizeof xml, "%s/fixture.assxml", dir);
    snprintf(cmd, sizeof cmd, "assimp dump '%s' '%s' -xml >/dev/null 2>&1", FIXTURE("positions.bvh"), xml);
    ck_assert_int_eq(system(cmd), 0);
    sw_bvh fix;
    read_fixture(FIXTURE("positions.bvh"), &fix);
    const sw_skeleton *s = &fix.skeleton;
    assimp_keys k = {fix.frame_count, s->joint_count, NULL, NULL};
    k.pos = calloc((size_t)k.frames * (size_t)k.joints * 3, sizeof *k.pos);
    k.rot = calloc((size_t)k.frames * (size_t)k.joints * 4, sizeof *k.rot);
    FILE *in = fopen(xml, "r");
    ck_assert_ptr_nonnull(in);
    ck_assert(parse_assxml(in, s, &k));
    fclose(in);
    sw_joint_world *w;
    ck_assert_int_eq(sw_fk_bvh(&fix, &w), SW_OK);
    double worst = 0.0, (*wp)[3] = malloc((size_t)k.joints * sizeof *wp), (*wq)[4] = malloc((size_t)k.joints * sizeof *wq);
    for (int f = 0; f < k.frames; f++)
        for (int j = 0; j < k.joints; j++) {
            size_t at = (size_t)j * (size_t)k.frames + (size_t)f;
            const double *t = k.pos + 3 * at, *q = k.rot + 4 * at;
            int p = s->joints[j].parent;
            if (p < 0) {
                memcpy(wp[j], t, sizeof wp[j]);
                memcpy(wq[j], q, sizeof wq[j]);
            } else {
                double moved[3];
                quat_rotate(wq[p], t, moved);
                for (int c = 0; c < 3; c++) wp[j][c] = wp[p][c] + moved[c];
                quat_mul(wq[p], q, wq[j]);
            }
            const float *ours = w[(size_t)f * (size_t)k.joints + (size_t)j].position;
            double d = sqrt(pow(wp[j][0] - ours[0], 2) + pow(wp[j][1] - ours[1], 2) + pow(wp[j][2] - ours[2], 2));
            if (d > worst) worst = d;
        }
    fprintf(stderr, "per_joint_positions_match_assimp: largest distance %.3g cm over %d frames x %d joints\n", worst,
            k.frames, k.joints);
    ck_assert_msg(worst < 5e-3, "a joint %.3g cm from where assimp puts it", worst);
    free(wp);
    free(wq);
    free(w);
    free(k.pos);
    free(k.rot);
    sw_bvh_free(&fix);
    sw_test_remove_dir(dir);
}
END_TEST

/* ---- the up axis ------------------------------------------------------------------------ */

START_TEST(up_axis_detected) {
    sw_bvh src, fix, zup;
    source_walk(&src);
    read_fixture(FIXTURE("positions.bvh"), &fix);
    read_fixture(FIXTURE("zup.bvh"), &zup);
    sw_up_detection d;
    ck_assert_int_eq(sw_bvh_detect_up(&src, &d), SW_OK);
    ck_assert_int_eq(d.axis, SW_UP_Y);
    ck_assert(d.feet_found && d.alignment > 0.99 && d.hang[1] < -0.99);
    /* the generator's legs: hip joint 92 cm up, ankles 7 cm above the ground, half a hip
     * width aside, swinging: the mean root-to-feet distance is 80-95 cm */
    ck_assert_msg(d.hang_length > 80 && d.hang_length < 95, "hang %g", d.hang_length);
    ck_assert_int_eq(sw_bvh_detect_up(&fix, &d), SW_OK);
    ck_assert_int_eq(d.axis, SW_UP_Y);
    ck_assert_int_eq(sw_bvh_detect_up(&zup, &d), SW_OK);
    ck_assert_int_eq(d.axis, SW_UP_Z);
    ck_assert(d.alignment > 0.99 && d.hang[2] < -0.99);
    /* upside down (Y up turned twice: legs along +Y) is nobody's up axis */
    ck_assert_int_eq(sw_bvh_change_up(&zup, SW_UP_Y, SW_UP_Z, NULL), SW_OK);
    ck_assert_int_eq(sw_bvh_detect_up(&zup, &d), SW_OK);
    ck_assert_int_eq(d.axis, SW_UP_UNKNOWN);
    sw_bvh_free(&src);
    sw_bvh_free(&fix);
    sw_bvh_free(&zup);
}
END_TEST

START_TEST(up_axis_of_every_cmu_file_is_y) {
    /* The real captures are Y up; their legs hang within 13 degrees of -Y (131_01_max, a
     * run, is the least aligned at 0.977). */
    if (!sw_test_cmu_dir()) {
        sw_test_skip("up_axis_of_every_cmu_file_is_y", "../shared/data/cmu is absent");
        return;
    }
    for (int i = 0; sw_test_cmu_all[i]; i++) {
        char path[1024];
        sw_bvh bvh;
        read_fixture(sw_test_cmu_path(sw_test_cmu_all[i], path, sizeof path), &bvh);
        sw_up_detection d;
        ck_assert_int_eq(sw_bvh_detect_up(&bvh, &d), SW_OK);
        ck_assert_msg(d.axis == SW_UP_Y && d.alignment > 0.95, "%s: %s, alignment %.3f", sw_test_cmu_all[i],
                      sw_up_axis_name(d.axis), d.alignment);
        sw_bvh_free(&bvh);
    }
}
END_TEST

/* The right-foot contacts and the level cycle's ground speed of a clip. */
static void walk_measures(const sw_bvh *bvh, sw_gait *gait, double *ground_speed) {
    sw_error err;
    ck_assert_msg(sw_gait_find(bvh, NULL, gait, &err) == SW_OK, "%s", err.message);
    sw_level_cycle cycle;
    ck_assert_msg(sw_level_cycle_from_bvh(bvh, NULL, 1.0, &cycle, &err) == SW_OK, "%s", err.message);
    *ground_speed = cycle.travel.ground_speed;
    sw_level_cycle_free(&cycle);
}

START_TEST(z_up_walk_read_as_y_up) {
    /* Blender's Z-up export of the walk, oriented as the tools read it: the same contacts at
     * the same frames and the same ground speed as the source walk (the belt's, to the
     * fixture's frame-time rounding, 1e-5). Taken as it is, the walk is not found right. */
    sw_bvh src, zup;
    source_walk(&src);
    read_fixture(FIXTURE("zup.bvh"), &zup);
    sw_gait want, got;
    double want_speed, got_speed;
    walk_measures(&src, &want, &want_speed);
    ck_assert_int_ge(want.contact_count, 3);

    sw_gait wrong;
    sw_error err;
    sw_result r = sw_gait_find(&zup, NULL, &wrong, &err);
    ck_assert(r != SW_OK || wrong.contact_count != want.contact_count ||
              memcmp(wrong.contacts, want.contacts, (size_t)want.contact_count * sizeof *want.contacts) != 0);
    if (r == SW_OK) sw_gait_free(&wrong);

    sw_up_detection d;
    ck_assert_int_eq(sw_bvh_orient(&zup, SW_UP_UNKNOWN, &d, &err), SW_OK);
    ck_assert(d.axis == SW_UP_Z && d.converted);
    ck_assert_msg(max_fk_distance(&src, &zup, NULL, 1.0) < FIXTURE_TOLERANCE, "converted pose off");
    walk_measures(&zup, &got, &got_speed);
    ck_assert_int_eq(got.contact_count, want.contact_count);
    for (int i = 0; i < want.contact_count; i++) ck_assert_int_eq(got.contacts[i], want.contacts[i]);
    fprintf(stderr, "z_up_walk_read_as_y_up: contacts at frame %d, %d, ...; ground speed %.4f (source %.4f)\n",
            got.contacts[0], got.contacts[1], got_speed, want_speed);
    ck_assert_msg(fabs(got_speed - want_speed) < 1e-4 * want_speed, "ground speed %g, source %g", got_speed, want_speed);
    sw_gait_free(&want);
    sw_gait_free(&got);
    sw_bvh_free(&src);
    sw_bvh_free(&zup);
}
END_TEST

/* ---- the conversions, each against forward kinematics --------------------------------- */

START_TEST(change_up_turns_the_pose) {
    /* Y -> Z puts every joint at y_to_z x where it was (to double rounding, then float FK's);
     * Z -> Y brings the channels back within 1e-9 degrees. */
    sw_bvh src, turned;
    source_walk(&src);
    source_walk(&turned);
    ck_assert_int_eq(sw_bvh_change_up(&turned, SW_UP_Y, SW_UP_Z, NULL), SW_OK);
    ck_assert_msg(max_fk_distance(&src, &turned, y_to_z, 1.0) < 1e-4, "Y->Z pose off");
    ck_assert_int_eq(sw_bvh_change_up(&turned, SW_UP_Z, SW_UP_Y, NULL), SW_OK);
    size_t n = (size_t)src.frame_count * (size_t)src.skeleton.channel_count;
    double worst = 0.0;
    for (size_t i = 0; i < n; i++) worst = fmax(worst, fabs(src.values[i] - turned.values[i]));
    ck_assert_msg(worst < 1e-9, "round trip off by %g", worst);
    (void)z_to_y;
    sw_bvh_free(&src);
    sw_bvh_free(&turned);
}
END_TEST

START_TEST(rotation_order_keeps_the_pose) {
    /* Every joint's rotations in each of the six orders: the same placements (float FK's
     * rounding, ~1e-5 cm) and a layout that lists the order's axes. */
    sw_bvh src, re;
    source_walk(&src);
    source_walk(&re);
    sw_error err;
    ck_assert_msg(sw_bvh_set_rotation_order(&re, (sw_rotation_order)_i, &err) == SW_OK, "%s", err.message);
    sw_rotation_order got;
    for (int j = 0; j < re.skeleton.joint_count; j++) {
        ck_assert(sw_joint_rotation_order(&re.skeleton.joints[j], &got));
        ck_assert_int_eq(got, _i);
    }
    ck_assert_msg(max_fk_distance(&src, &re, NULL, 1.0) < 1e-4, "order %s: pose off", sw_rotation_order_name(got));
    sw_bvh_free(&src);
    sw_bvh_free(&re);
}
END_TEST

START_TEST(scale_and_cut) {
    sw_bvh src, scaled;
    source_walk(&src);
    source_walk(&scaled);
    ck_assert_int_eq(sw_bvh_scale(&scaled, 0.01, NULL), SW_OK); /* centimetres to metres */
    ck_assert_msg(max_fk_distance(&src, &scaled, NULL, 0.01) < 1e-6, "scaled pose off");
    ck_assert_int_eq(sw_bvh_scale(&scaled, 0.0, NULL), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_bvh_scale(&scaled, NAN, NULL), SW_ERROR_INVALID_ARGUMENT);

    size_t c = (size_t)src.skeleton.channel_count;
    sw_bvh cut;
    source_walk(&cut);
    ck_assert_int_eq(sw_bvh_cut(&cut, 10, 20, NULL), SW_OK);
    ck_assert_int_eq(cut.frame_count, 20);
    ck_assert_int_eq(memcmp(cut.values, src.values + 10 * c, 20 * c * sizeof *cut.values), 0);
    ck_assert_int_eq(sw_bvh_cut(&cut, 5, 16, NULL), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_bvh_cut(&cut, -1, 2, NULL), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(cut.frame_count, 20);
    sw_bvh_free(&src);
    sw_bvh_free(&scaled);
    sw_bvh_free(&cut);
}
END_TEST

START_TEST(unconvertible_joints_are_refused_unchanged) {
    /* A joint with two of three position channels cannot be turned (its turned translation
     * needs the third): refused, naming the joint, nothing changed. */
    sw_bvh src;
    source_walk(&src);
    sw_joint *hips = &src.skeleton.joints[0];
    hips->channels[2] = SW_CHANNEL_XROTATION; /* Xposition Yposition Xrotation Zrotation Xrotation ... */
    double before = src.values[0], offset = src.skeleton.joints[1].offset[1];
    sw_error err;
    ck_assert_int_eq(sw_bvh_change_up(&src, SW_UP_Z, SW_UP_Y, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_ptr_nonnull(strstr(err.message, "'Hips'"));
    ck_assert_double_eq(src.values[0], before);
    ck_assert_double_eq(src.skeleton.joints[1].offset[1], offset);
    ck_assert_int_eq(sw_bvh_set_rotation_order(&src, SW_ORDER_XYZ, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_bvh_change_up(&src, SW_UP_UNKNOWN, SW_UP_Y, &err), SW_ERROR_INVALID_ARGUMENT);
    sw_bvh_free(&src);
}
END_TEST

/* ---- slopewalk convert ------------------------------------------------------------------- */

static char out[1 << 16];

START_TEST(convert_command) {
    char dir[256], args[2048], path[300];
    sw_test_temp_dir(dir, sizeof dir);
    sw_bvh src, got;
    source_walk(&src);

    /* Z up in, Y up out by default, with the warning naming the file */
    snprintf(path, sizeof path, "%s/yup.bvh", dir);
    snprintf(args, sizeof args, "convert '%s' -o '%s' --digits 17", FIXTURE("zup.bvh"), path);
    ck_assert_int_eq(sw_test_run_cli(args, out, sizeof out), 0);
    ck_assert_msg(strstr(out, "zup.bvh looks Z up"), "%s", out);
    read_fixture(path, &got);
    ck_assert_msg(max_fk_distance(&src, &got, NULL, 1.0) < FIXTURE_TOLERANCE, "convert to Y up: pose off");
    sw_bvh_free(&got);

    /* --up z says so (no warning); frames, metres, ZXY and back to Z up on the way */
    snprintf(args, sizeof args, "convert '%s' -o '%s' --up z --to-up z --frames 10:40 --scale 0.01 --order ZXY",
             FIXTURE("zup.bvh"), path);
    ck_assert_int_eq(sw_test_run_cli(args, out, sizeof out), 0);
    ck_assert_msg(!strstr(out, "warning"), "%s", out);
    read_fixture(path, &got);
    ck_assert_int_eq(got.frame_count, 30);
    sw_rotation_order order;
    ck_assert(sw_joint_rotation_order(&got.skeleton.joints[3], &order) && order == SW_ORDER_ZXY);
    ck_assert_int_eq(sw_bvh_cut(&src, 10, 30, NULL), SW_OK);
    ck_assert_msg(max_fk_distance(&src, &got, y_to_z, 0.01) < 1e-5, "convert Z->Z cut/scale/order: pose off");
    sw_bvh_free(&got);

    /* info says what it found, and that the tools turn it */
    snprintf(args, sizeof args, "info '%s'", FIXTURE("zup.bvh"));
    ck_assert_int_eq(sw_test_run_cli(args, out, sizeof out), 0);
    ck_assert_msg(strstr(out, "up axis:    z (") && strstr(out, "the tools read it as Y up"), "%s", out);

    /* usage errors (2) and bad input (1) */
    ck_assert_int_eq(sw_test_run_cli("convert in.bvh", out, sizeof out), 2);
    ck_assert_int_eq(sw_test_run_cli("convert in.bvh -o x.bvh --order ABC", out, sizeof out), 2);
    ck_assert_int_eq(sw_test_run_cli("convert in.bvh -o x.bvh --frames 9:3", out, sizeof out), 2);
    ck_assert_int_eq(sw_test_run_cli("convert in.bvh -o x.bvh --up w", out, sizeof out), 2);
    ck_assert_int_eq(sw_test_run_cli("convert in.bvh -o x.bvh --scale 0", out, sizeof out), 2);
    snprintf(args, sizeof args, "convert '%s' -o '%s/x.bvh' --frames 200:", FIXTURE("zup.bvh"), dir);
    ck_assert_int_eq(sw_test_run_cli(args, out, sizeof out), 1);
    ck_assert_msg(strstr(out, "not within the clip"), "%s", out);
    snprintf(args, sizeof args, "convert '%s/bad/empty.bvh' -o '%s/x.bvh'", SW_TEST_DATA_DIR, dir);
    ck_assert_int_eq(sw_test_run_cli(args, out, sizeof out), 1);
    sw_bvh_free(&src);
    sw_test_remove_dir(dir);
}
END_TEST

Suite *sw_convert_suite(void) {
    Suite *s = suite_create("convert");
    TCase *tc = tcase_create("convert");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, per_joint_positions_give_the_source_pose);
    tcase_add_test(tc, per_joint_positions_survive_the_writer);
    tcase_add_test(tc, per_joint_positions_match_assimp);
    tcase_add_test(tc, up_axis_detected);
    tcase_add_test(tc, z_up_walk_read_as_y_up);
    tcase_add_test(tc, change_up_turns_the_pose);
    tcase_add_loop_test(tc, rotation_order_keeps_the_pose, 0, SW_ORDER_COUNT_);
    tcase_add_test(tc, scale_and_cut);
    tcase_add_test(tc, unconvertible_joints_are_refused_unchanged);
    tcase_add_test(tc, convert_command);
    suite_add_tcase(s, tc);
    TCase *cmu = tcase_create("cmu");
    tcase_set_tags(cmu, SW_TEST_CMU_TAG);
    tcase_set_timeout(cmu, 60);
    tcase_add_test(cmu, up_axis_of_every_cmu_file_is_y);
    suite_add_tcase(s, cmu);
    return s;
}
