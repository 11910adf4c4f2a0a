/* Synthesis (sw_synth and `slopewalk synth`): at slope 0 the output is the input cycle's own
 * frames (treadmill and overground), the frame count follows T(slope), the root travels
 * without jumps, slopes beyond the extrapolation limit are clamped, a walk on another
 * skeleton is refused when the layout is strict (tests/check_retarget.c has the retargeted
 * case), and the tool's exit statuses and messages. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"

Suite *sw_synth_suite(void);

/* The fixture: a 6-person set at 0, 5, 10, 15, 20 degrees (6 s clips), its fit and model, and
 * the level walk of a person outside the set, made once per process. */
static const double set_slopes[] = {0, 5, 10, 15, 20};
static sw_gen_desc g_desc;
static char g_dir[64];
static char g_model_path[128], g_level_path[128];
static sw_model *g_model;
static sw_bvh g_level; /* person 6's level walk (not in the set) */
static sw_bvh g_over;  /* the same walk made overground (see make_overground) */
static double g_over_speed;
static char g_setup_error[SW_ERROR_FILE_MAX + SW_ERROR_MESSAGE_MAX + 8] = "the fixture did not run";

static const double HEADING_DEG = 30.0;
static const double PI = 3.14159265358979323846;

/* An overground walk from a treadmill walk: the whole motion turned about +Y by 30 degrees
 * (root position and root orientation) and the root carried forward along that heading at
 * the belt speed, so the stance foot stands still on the ground as in a real overground walk. */
static int make_overground(const sw_bvh *in, double speed, sw_bvh *out) {
    if (sw_bvh_create(&in->skeleton, in->frame_count, in->frame_time, out) != SW_OK) return 0;
    memcpy(out->values, in->values, (size_t)in->frame_count * 66 * sizeof *out->values);
    double h = HEADING_DEG * PI / 180.0, ch = cos(h), sh = sin(h);
    double yaw[3] = {0, HEADING_DEG, 0}, turn[3][3];
    sw_euler_to_rotation(yaw, SW_ORDER_ZXY, turn);
    double previous[3];
    for (int f = 0; f < in->frame_count; f++) {
        double *row = out->values + (size_t)f * 66;
        double t = f * in->frame_time, x = row[0], z = row[2];
        row[0] = ch * x + sh * z + sh * speed * t;
        row[2] = -sh * x + ch * z + ch * speed * t;
        /* the root's rotation channels are Z X Y (channels 3, 4, 5) */
        double xyz[3] = {row[4], row[5], row[3]}, m[3][3], w[3][3];
        sw_euler_to_rotation(xyz, SW_ORDER_ZXY, m);
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++) w[a][b] = turn[a][0] * m[0][b] + turn[a][1] * m[1][b] + turn[a][2] * m[2][b];
        double near[3] = {xyz[0], xyz[1] + HEADING_DEG, xyz[2]}, back[3];
        sw_rotation_to_euler((const double(*)[3])w, SW_ORDER_ZXY, f ? previous : near, back);
        row[4] = back[0];
        row[5] = back[1];
        row[3] = back[2];
        memcpy(previous, back, sizeof previous);
    }
    return 1;
}

static void setup_model(void) {
    memset(&g_desc, 0, sizeof g_desc);
    g_desc.seed = 2;
    g_desc.people = 6;
    g_desc.slope_count = 5;
    g_desc.slopes_deg = set_slopes;
    g_desc.duration_s = 6.0;
    if (!sw_test_temp_dir(g_dir, sizeof g_dir)) return;
    char set[128], manifest[160];
    snprintf(set, sizeof set, "%s/set", g_dir);
    snprintf(manifest, sizeof manifest, "%s/manifest.tsv", set);
    snprintf(g_model_path, sizeof g_model_path, "%s/model.swm", g_dir);
    snprintf(g_level_path, sizeof g_level_path, "%s/level.bvh", g_dir);
    sw_error err;
    sw_fit fit;
    if (sw_gen_write_set(&g_desc, set, NULL, &err) != SW_OK || sw_fit_run(manifest, NULL, &fit, &err) != SW_OK) {
        snprintf(g_setup_error, sizeof g_setup_error, "%s: %s", err.file, err.message);
        return;
    }
    sw_model_data data;
    sw_fit_model_data(&fit, &data);
    sw_result r = sw_model_write_file(&data, g_model_path, &err);
    sw_fit_free(&fit);
    if (r != SW_OK || sw_model_load_file(g_model_path, NULL, &g_model) != SW_OK) {
        snprintf(g_setup_error, sizeof g_setup_error, "cannot write or load the model");
        return;
    }
    sw_level_cycle lc;
    if (sw_gen_walk(&g_desc, 6, 0.0, &g_level, NULL) != SW_OK ||
        sw_bvh_write_file(&g_level, g_level_path, NULL, &err) != SW_OK ||
        sw_level_cycle_from_bvh(&g_level, NULL, 1.0, &lc, &err) != SW_OK) {
        snprintf(g_setup_error, sizeof g_setup_error, "cannot make the level walk");
        return;
    }
    g_over_speed = lc.travel.ground_speed;
    sw_level_cycle_free(&lc);
    if (!make_overground(&g_level, g_over_speed, &g_over)) return;
    g_setup_error[0] = '\0';
}

static void teardown_model(void) {
    sw_model_destroy(g_model);
    g_model = NULL;
    sw_bvh_free(&g_level);
    sw_bvh_free(&g_over);
    sw_test_remove_dir(g_dir);
}

static void need_model(void) { ck_assert_msg(g_setup_error[0] == '\0', "fixture: %s", g_setup_error); }

/* The method's pose through the runtime, the feet as it leaves them (no foot IK: the tests
 * here check the method's synthesis; check_feet and the feet table measure the IK's). */
static void synth_ok(const sw_bvh *in, double slope, int cycles, sw_bvh *out, sw_synth_result *res) {
    sw_synth_options o = {0};
    o.slope = slope;
    o.cycles = cycles;
    o.no_ik = 1;
    o.name = "level.bvh";
    sw_error err;
    sw_result r = sw_synth(g_model, in, &o, out, res, &err);
    ck_assert_msg(r == SW_OK, "slope %g: %s: %s", slope, sw_result_string(r), err.message);
}

/* Angles equal to 1e-4 degree (the level cycle is kept in floats: 2^-24 x 180 = 1e-5) and root
 * positions to 1e-3 cm (floats of the prepared, travel-free root: 2^-24 x 100 cm = 6e-6 cm,
 * the travel put back in double). Channels 0-2 are the root's position. The frames within
 * the closing window of either end of the cycle (a tenth of it: the runtime closes the bound
 * cycle at its seam, docs/runtime.md, which check_character holds to its bounds) are not
 * compared. */
static void expect_same_frames(const sw_bvh *got, int from, const sw_bvh *want, int want_from, int count,
                               int compare_root_rotation_as_matrix) {
    double worst_angle = 0, worst_position = 0;
    const int window = count / 10 > 2 ? count / 10 : 2;
    for (int f = window + 1; f < count - window; f++) {
        const double *a = got->values + (size_t)(from + f) * 66, *b = want->values + (size_t)(want_from + f) * 66;
        for (int c = 0; c < 66; c++) {
            if (compare_root_rotation_as_matrix && c >= 3 && c < 6) continue;
            double e = fabs(a[c] - b[c]);
            if (c < 3) {
                if (e > worst_position) worst_position = e;
            } else if (e > worst_angle) {
                worst_angle = e;
            }
            ck_assert_msg(e <= (c < 3 ? 1e-3 : 1e-4), "frame %d channel %d: %.9g, expected %.9g", f, c, a[c], b[c]);
        }
        if (compare_root_rotation_as_matrix) {
            /* the Euler branch may differ: compare the rotations; 1e-4 degree is 1.7e-6 rad */
            double xa[3] = {a[4], a[5], a[3]}, xb[3] = {b[4], b[5], b[3]}, ma[3][3], mb[3][3];
            sw_euler_to_rotation(xa, SW_ORDER_ZXY, ma);
            sw_euler_to_rotation(xb, SW_ORDER_ZXY, mb);
            for (int i = 0; i < 3; i++)
                for (int j = 0; j < 3; j++) ck_assert_double_eq_tol(ma[i][j], mb[i][j], 1e-4 * PI / 180.0);
        }
    }
    printf("slope 0: %d frames equal to %.2g deg and %.2g cm\n", count - 2 * window - 1, worst_angle, worst_position);
}

/* At slope 0 the output's first N-1 frames are the input cycle's frames first_frame.. (away
 * from the seam's closing window): the runtime adds 0 x D and the cycle keeps its own length. */
START_TEST(slope_0_reproduces_a_treadmill_walk) {
    need_model();
    sw_level_cycle lc;
    sw_error err;
    ck_assert_int_eq(sw_level_cycle_from_bvh(&g_level, NULL, 1.0, &lc, &err), SW_OK);
    ck_assert_int_eq(lc.travel.treadmill, 1);
    sw_bvh out;
    sw_synth_result res;
    synth_ok(&g_level, 0.0, 2, &out, &res);
    ck_assert_int_eq(res.clamped, 0);
    ck_assert_double_eq(res.slope_used, 0.0);
    ck_assert_double_eq_tol(res.own_duration, (lc.frame_count - 1) / 120.0, 1e-12);
    ck_assert_double_eq_tol(res.cycle_duration, res.own_duration, 1e-6);
    ck_assert_int_eq(res.frames, 2 * (lc.frame_count - 1)); /* two cycles without their closing frames */
    ck_assert_int_eq(out.frame_count, res.frames);
    ck_assert_double_eq(out.frame_time, g_level.frame_time);
    ck_assert_int_eq(out.skeleton.joint_count, 21);
    expect_same_frames(&out, 0, &g_level, lc.first_frame, lc.frame_count - 1, 0);
    sw_level_cycle_free(&lc);
    sw_bvh_free(&out);
}
END_TEST

START_TEST(slope_0_reproduces_an_overground_walk) {
    need_model();
    sw_level_cycle lc;
    sw_error err;
    ck_assert_int_eq(sw_level_cycle_from_bvh(&g_over, NULL, 1.0, &lc, &err), SW_OK);
    /* it is an overground walk heading 30 degrees, at the belt speed */
    ck_assert_int_eq(lc.travel.treadmill, 0);
    ck_assert_double_eq_tol(lc.travel.heading_deg, HEADING_DEG, 0.5);
    ck_assert_double_eq_tol(lc.travel.velocity[2], g_over_speed, 0.05 * g_over_speed);
    sw_bvh out;
    sw_synth_result res;
    synth_ok(&g_over, 0.0, 2, &out, &res);
    ck_assert_int_eq(res.frames, 2 * (lc.frame_count - 1));
    expect_same_frames(&out, 0, &g_over, lc.first_frame, lc.frame_count - 1, 1);
    sw_level_cycle_free(&lc);
    sw_bvh_free(&out);
}
END_TEST

/* With strict_layout, a CMU capture's other skeleton (43 joints, root "hip" with Z Y X
 * rotations) is refused, and the message names the first joint that differs. */
START_TEST(another_skeleton_is_refused) {
    need_model();
    char path[1024];
    if (!sw_test_cmu_path("35_01", path, sizeof path)) {
        sw_test_skip("synth of a CMU walk", "../shared/data/cmu is absent");
        return;
    }
    sw_bvh cmu, out;
    sw_error err;
    ck_assert_int_eq(sw_bvh_read_file(path, NULL, &cmu, &err), SW_OK);
    sw_synth_options o = {0};
    o.slope = 10;
    o.name = path;
    o.strict_layout = 1;
    sw_synth_result res;
    ck_assert_int_eq(sw_synth(g_model, &cmu, &o, &out, &res, &err), SW_ERROR_LAYOUT_MISMATCH);
    ck_assert_int_eq(err.result, SW_ERROR_LAYOUT_MISMATCH);
    ck_assert_str_eq(err.file, path);
    ck_assert_msg(strstr(err.message, "the skeleton is not the model's: joint 0 is named 'hip', the model's 'Hips'"),
                  "%s", err.message);
    ck_assert_ptr_null(out.values);
    sw_bvh_free(&cmu);
    /* the generator's skeleton with one joint renamed: that joint is named */
    sw_bvh copy;
    ck_assert_int_eq(sw_bvh_create(&g_level.skeleton, g_level.frame_count, g_level.frame_time, &copy), SW_OK);
    memcpy(copy.values, g_level.values, (size_t)g_level.frame_count * 66 * sizeof *copy.values);
    snprintf(copy.skeleton.joints[17].name, SW_NAME_MAX, "RightThigh");
    ck_assert_int_eq(sw_synth(g_model, &copy, &o, &out, &res, &err), SW_ERROR_LAYOUT_MISMATCH);
    ck_assert_msg(strstr(err.message, "joint 17 is named 'RightThigh', the model's 'RightUpLeg'"), "%s", err.message);
    /* the same joints with one channel order changed: the channel is named, not only
     * "differs in name, parent or channels" */
    snprintf(copy.skeleton.joints[17].name, SW_NAME_MAX, "RightUpLeg");
    sw_channel_type first = copy.skeleton.joints[17].channels[0];
    copy.skeleton.joints[17].channels[0] = copy.skeleton.joints[17].channels[1];
    copy.skeleton.joints[17].channels[1] = first;
    ck_assert_int_eq(sw_synth(g_model, &copy, &o, &out, &res, &err), SW_ERROR_LAYOUT_MISMATCH);
    ck_assert_msg(strstr(err.message, "(joint 17 'RightUpLeg', its channel 0) is Xrotation, the model's is Zrotation"),
                  "%s", err.message);
    sw_bvh_free(&copy);
}
END_TEST

START_TEST(bad_options_are_refused) {
    need_model();
    sw_bvh out;
    sw_synth_result res;
    sw_error err;
    sw_synth_options o = {0};
    o.slope = NAN;
    ck_assert_int_eq(sw_synth(g_model, &g_level, &o, &out, &res, &err), SW_ERROR_INVALID_ARGUMENT);
    o.slope = 5;
    o.cycles = 1001;
    ck_assert_int_eq(sw_synth(g_model, &g_level, &o, &out, &res, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_ptr_nonnull(strstr(err.message, "cycles 1 to 1000"));
    o.cycles = 0;
    o.extrapolation = 0.5;
    ck_assert_int_eq(sw_synth(g_model, &g_level, &o, &out, &res, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_synth(NULL, &g_level, &o, &out, &res, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_synth(g_model, NULL, &o, &out, &res, &err), SW_ERROR_INVALID_ARGUMENT);
}
END_TEST

/* Frames: cycles x T(slope) x fps, more at 20 than at 0; the root travels on without a jump
 * where one cycle loops into the next. */
START_TEST(frames_follow_the_cycle_and_the_root_travels_on) {
    need_model();
    sw_bvh out0, out20;
    sw_synth_result r0, r20;
    const int cycles = 3;
    synth_ok(&g_over, 0.0, cycles, &out0, &r0);
    synth_ok(&g_over, 20.0, cycles, &out20, &r20);
    ck_assert_int_eq(r0.frames, (int)floor(cycles * r0.cycle_duration * 120.0 + 0.5));
    ck_assert_int_eq(r20.frames, (int)floor(cycles * r20.cycle_duration * 120.0 + 0.5));
    ck_assert_int_eq(out20.frame_count, r20.frames);
    ck_assert_double_gt(r20.cycle_duration, r0.cycle_duration);
    ck_assert_int_gt(r20.frames, r0.frames);
    /* cycle stretched by the model's line: T(20) / T(0) = T_line(20) / T_line(0) */
    sw_model_side side;
    ck_assert_int_eq(sw_model_get_side(g_model, 0, &side), SW_OK);
    double stretch = (side.cycle_intercept + 20.0 * side.cycle_slope) / side.cycle_intercept;
    ck_assert_double_eq_tol(r20.cycle_duration / r20.own_duration, stretch, 1e-6 * stretch);
    printf("synth: %d frames at 0, %d at 20 (T %.4f s -> %.4f s)\n", r0.frames, r20.frames, r0.cycle_duration,
           r20.cycle_duration);
    /* Every step of the root: the travel of one frame (stride kept: the walking speed times
     * T_own / T) plus the sway and surge of the pelvis. The generated walker's pelvis surges
     * as real walkers' do (its speed over the ground changes through the stride), by up to
     * about 0.5 cm a frame at 120 fps on this walk, and drops by up to about 1 cm a frame
     * just before the right contact: so the bounds are the input's own largest horizontal
     * deviation from its mean travel (at 20 deg see below) and its largest vertical step,
     * each plus 0.3 cm. A loop
     * that lost the travel would jump back by a stride (over 1 m), one that kept the pose's
     * own offset twice by tens of cm. */
    double rise = 0, surge[2] = {0, 0}, mean_step = g_over_speed / 120.0;
    for (int f = 0; f + 1 < g_over.frame_count; f++) {
        const double *a = g_over.values + (size_t)f * 66, *b = a + 66;
        rise = fmax(rise, fabs(b[1] - a[1]));
        surge[0] = fmax(surge[0], fabs(sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[2] - a[2]) * (b[2] - a[2])) - mean_step));
    }
    /* at 20 deg the output's surge is the level walk's plus the model's change of it, which
     * is at most the surge of a 20-degree walk (the pelvis's speed changes more through a
     * stride uphill): the person's own generated 20-degree treadmill walk's, added */
    sw_bvh own20;
    ck_assert_int_eq(sw_gen_walk(&g_desc, 6, 20.0, &own20, NULL), SW_OK);
    for (int f = 0; f + 1 < own20.frame_count; f++) {
        const double *a = own20.values + (size_t)f * 66, *b = a + 66;
        surge[1] = fmax(surge[1], sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[2] - a[2]) * (b[2] - a[2])));
    }
    sw_bvh_free(&own20);
    printf("the input's largest vertical root step: %.3f cm, horizontal deviation %.3f cm a frame (%.3f at 20 deg)\n",
           rise, surge[0], surge[1]);
    rise += 0.3;
    surge[0] += 0.3;
    surge[1] += surge[0] + 0.3;
    const sw_bvh *outs[2] = {&out0, &out20};
    const sw_synth_result *rs[2] = {&r0, &r20};
    for (int k = 0; k < 2; k++) {
        const sw_bvh *o = outs[k];
        double step = g_over_speed * rs[k]->own_duration / rs[k]->cycle_duration / 120.0, worst = 0;
        for (int f = 0; f + 1 < o->frame_count; f++) {
            const double *a = o->values + (size_t)f * 66, *b = a + 66;
            double dx = b[0] - a[0], dy = b[1] - a[1], dz = b[2] - a[2];
            double e = fabs(sqrt(dx * dx + dz * dz) - step);
            if (e > worst) worst = e;
            ck_assert_msg(e < surge[k], "slope %s frame %d: the root moves %.3f cm, the travel is %.3f cm a frame",
                          k ? "20" : "0", f, sqrt(dx * dx + dz * dz), step);
            /* a walk that travels climbs the slope with its travel: dz tan(slope) more */
            double climb = dy - (dx * sin(HEADING_DEG * PI / 180.0) + dz * cos(HEADING_DEG * PI / 180.0)) *
                                    (k ? tan(20.0 * PI / 180.0) : 0.0);
            ck_assert_msg(fabs(climb) < rise, "slope %s frame %d: the root rises %.3f cm beyond the slope's", k ? "20" : "0",
                          f, climb);
            /* along the heading, forward */
            ck_assert_double_gt(dx * sin(HEADING_DEG * PI / 180.0) + dz * cos(HEADING_DEG * PI / 180.0), 0.0);
        }
        printf("slope %s: travel %.3f cm a frame, largest deviation of a step %.3f cm\n", k ? "20" : "0", step, worst);
    }
    sw_bvh_free(&out0);
    sw_bvh_free(&out20);
}
END_TEST

/* The runtime's policy through sw_synth: the model's data reach 20 degrees, the default
 * extrapolation is 1.5 x, so 25 and 30 are used as asked and 45 is clamped to 30. Below 0 an
 * uphill-only model walks level. */
START_TEST(extrapolation_is_clamped) {
    need_model();
    static const struct {
        double ask, used;
        int clamped;
    } cases[] = {{25.0, 25.0, 0}, {30.0, 30.0, 0}, {45.0, 30.0, 1}};
    double t30 = 0;
    for (int i = 0; i < 3; i++) {
        sw_bvh out;
        sw_synth_result res;
        synth_ok(&g_level, cases[i].ask, 1, &out, &res);
        ck_assert_msg(res.clamped == cases[i].clamped, "slope %g: clamped %d", cases[i].ask, res.clamped);
        ck_assert_double_eq_tol(res.slope_used, cases[i].used, 1e-6);
        if (cases[i].ask == 30.0) t30 = res.cycle_duration;
        if (cases[i].ask == 45.0) ck_assert_double_eq(res.cycle_duration, t30);
        sw_bvh_free(&out);
    }
    sw_bvh out;
    sw_synth_result res;
    synth_ok(&g_level, -10.0, 1, &out, &res);
    ck_assert_double_eq(res.slope_used, 0.0);
    ck_assert_double_eq_tol(res.cycle_duration, res.own_duration, 1e-6);
    sw_bvh_free(&out);
}
END_TEST

static char out_text[1 << 16];

START_TEST(cli_synth) {
    need_model();
    char args[1024], out_path[160];
    snprintf(out_path, sizeof out_path, "%s/out10.bvh", g_dir);
    snprintf(args, sizeof args, "synth '%s' '%s' --slope 10 --cycles 3 -o '%s'", g_model_path, g_level_path, out_path);
    ck_assert_msg(sw_test_run_cli(args, out_text, sizeof out_text) == 0, "printed: %s", out_text);
    ck_assert_ptr_nonnull(strstr(out_text, "wrote "));
    sw_bvh written, direct;
    sw_error err;
    ck_assert_int_eq(sw_bvh_read_file(out_path, NULL, &written, &err), SW_OK);
    /* the same as the library's output for the same file (read back: 9 digits), the feet
     * planted by default as the library plants them with zeroed options */
    sw_bvh level;
    ck_assert_int_eq(sw_bvh_read_file(g_level_path, NULL, &level, &err), SW_OK);
    sw_synth_result res;
    sw_synth_options so = {0};
    so.slope = 10.0;
    so.cycles = 3;
    ck_assert_int_eq(sw_synth(g_model, &level, &so, &direct, &res, &err), SW_OK);
    ck_assert_int_eq(res.planted, 1);
    ck_assert_int_eq(written.frame_count, res.frames);
    ck_assert_int_eq(written.skeleton.channel_count, 66);
    for (size_t i = 0; i < (size_t)res.frames * 66; i++)
        ck_assert_double_eq_tol(written.values[i], direct.values[i], 1e-6 * (1 + fabs(direct.values[i])));
    sw_bvh_free(&written);
    sw_bvh_free(&direct);
    sw_bvh_free(&level);
}
END_TEST

static const char *const bad_synth_args[] = {
    "synth M L -o x.bvh",                   /* no --slope */
    "synth M L --slope 5",                  /* no -o */
    "synth M --slope 5 -o x.bvh",           /* no level walk */
    "synth M L --slope abc -o x.bvh",
    "synth M L --slope 5 --cycles 0 -o x.bvh",
    "synth M L --slope 5 --extrapolation 0.5 -o x.bvh",
    "synth M L --slope 5 --bogus -o x.bvh",
    "synth M L extra --slope 5 -o x.bvh",
};

START_TEST(cli_bad_arguments_exit_2) {
    ck_assert_msg(sw_test_run_cli(bad_synth_args[_i], out_text, sizeof out_text) == 2, "'%s' printed: %s",
                  bad_synth_args[_i], out_text);
    ck_assert_ptr_nonnull(strstr(out_text, "slopewalk synth"));
}
END_TEST

START_TEST(cli_missing_model_and_clamping) {
    need_model();
    char args[1024];
    snprintf(args, sizeof args, "synth /nonexistent/model.swm '%s' --slope 5 -o '%s/x.bvh'", g_level_path, g_dir);
    ck_assert_int_eq(sw_test_run_cli(args, out_text, sizeof out_text), 1);
    ck_assert_msg(strstr(out_text, "/nonexistent/model.swm: cannot load the model"), "printed: %s", out_text);
    snprintf(args, sizeof args, "synth '%s' /nonexistent/level.bvh --slope 5 -o '%s/x.bvh'", g_model_path, g_dir);
    ck_assert_int_eq(sw_test_run_cli(args, out_text, sizeof out_text), 1);
    ck_assert_msg(strstr(out_text, "/nonexistent/level.bvh: cannot open the file"), "printed: %s", out_text);
    snprintf(args, sizeof args, "synth '%s' '%s' --slope 45 --cycles 1 -o '%s/steep.bvh'", g_model_path, g_level_path,
             g_dir);
    ck_assert_msg(sw_test_run_cli(args, out_text, sizeof out_text) == 0, "printed: %s", out_text);
    ck_assert_msg(strstr(out_text, "slope_deg = 45 is beyond the extrapolation limit (data 0 to 20); clamped to 30"),
                  "printed: %s", out_text);
    /* 25 is inside the limit: no such message */
    snprintf(args, sizeof args, "synth '%s' '%s' --slope 25 --cycles 1 -o '%s/steep.bvh'", g_model_path, g_level_path,
             g_dir);
    ck_assert_int_eq(sw_test_run_cli(args, out_text, sizeof out_text), 0);
    ck_assert_ptr_null(strstr(out_text, "clamped"));
}
END_TEST

/* ---- a Blender-shaped set: position channels on every joint, XYZ rotations --------------- */

static sw_model *b_model;
static char b_dir[256], b_model_path[300];
static char b_setup_error[SW_ERROR_FILE_MAX + SW_ERROR_MESSAGE_MAX + 8] = "the fixture did not run";

/* The clip as Blender's default export has it: every joint with Xposition Yposition Zposition
 * (its translation: OFFSET, or the root's channels) and then its rotations, re-expressed in
 * XYZ. Returns 0 on failure. */
static int blender_shape(const sw_bvh *in, sw_bvh *out) {
    sw_skeleton s;
    if (sw_skeleton_copy(&in->skeleton, &s) != SW_OK) return 0;
    for (int i = 0, first = 0; i < s.joint_count; i++, first += 6) {
        sw_joint *j = &s.joints[i];
        sw_channel_type rot[6];
        int n = 0;
        for (int c = 0; c < j->channel_count; c++)
            if (j->channels[c] >= SW_CHANNEL_XROTATION) rot[n++] = j->channels[c];
        if (n != 3) return 0;
        for (int k = 0; k < 3; k++) j->channels[k] = (sw_channel_type)(SW_CHANNEL_XPOSITION + k), j->channels[3 + k] = rot[k];
        j->channel_count = 6;
        j->first_channel = first;
    }
    s.channel_count = 6 * s.joint_count;
    sw_result r = sw_bvh_create(&s, in->frame_count, in->frame_time, out);
    for (int f = 0; r == SW_OK && f < in->frame_count; f++)
        for (int i = 0; i < s.joint_count; i++) {
            const sw_joint *old = &in->skeleton.joints[i];
            const double *src = in->values + (size_t)f * (size_t)in->skeleton.channel_count + old->first_channel;
            double *dst = out->values + (size_t)f * (size_t)s.channel_count + 6 * i, *rot = dst + 3;
            memcpy(dst, old->offset, 3 * sizeof *dst);
            for (int c = 0; c < old->channel_count; c++) {
                if (old->channels[c] <= SW_CHANNEL_ZPOSITION) dst[old->channels[c]] = src[c];
                else *rot++ = src[c];
            }
        }
    sw_skeleton_free(&s);
    return r == SW_OK && sw_bvh_set_rotation_order(out, SW_ORDER_XYZ, NULL) == SW_OK;
}

static void setup_blender_model(void) {
    sw_gen_desc gen = sw_test_small_set(3);
    sw_error err = {0};
    char manifest[300];
    if (!sw_test_temp_dir(b_dir, sizeof b_dir)) return;
    sw_manifest m = {0};
    snprintf(manifest, sizeof manifest, "%s/manifest.tsv", b_dir);
    if (sw_gen_write_set(&gen, b_dir, NULL, &err) != SW_OK || sw_manifest_read(manifest, &m, &err) != SW_OK) {
        snprintf(b_setup_error, sizeof b_setup_error, "%s", err.message);
        return;
    }
    for (int i = 0; i < m.row_count; i++) {
        sw_bvh in, shaped;
        if (sw_bvh_read_file(m.rows[i].path, NULL, &in, &err) != SW_OK || !blender_shape(&in, &shaped) ||
            sw_bvh_write_file(&shaped, m.rows[i].path, &(sw_bvh_write_options){17}, &err) != SW_OK) {
            snprintf(b_setup_error, sizeof b_setup_error, "%s: reshaping failed", m.rows[i].path);
            sw_manifest_free(&m);
            return;
        }
        sw_bvh_free(&in);
        sw_bvh_free(&shaped);
    }
    sw_manifest_free(&m);
    sw_fit fit;
    sw_model_data data;
    snprintf(b_model_path, sizeof b_model_path, "%s/blender.swm", b_dir);
    if (sw_fit_run(manifest, NULL, &fit, &err) != SW_OK) {
        snprintf(b_setup_error, sizeof b_setup_error, "fit: %s", err.message);
        return;
    }
    sw_fit_model_data(&fit, &data);
    sw_result r = sw_model_write_file(&data, b_model_path, &err);
    if (r == SW_OK) r = sw_model_from_data(&data, NULL, &b_model, &err);
    sw_fit_free(&fit);
    if (r != SW_OK) snprintf(b_setup_error, sizeof b_setup_error, "model: %s", err.message);
    else b_setup_error[0] = '\0';
}

static void teardown_blender_model(void) {
    sw_model_destroy(b_model);
    b_model = NULL;
    sw_test_remove_dir(b_dir);
}

/* The largest distance between the joints of got's frames from.. and want's want_from.., away
 * from the closing window of the cycle's seam at either end (see expect_same_frames). */
static double max_joint_distance(const sw_bvh *got, int from, const sw_bvh *want, int want_from, int count) {
    int J = want->skeleton.joint_count;
    sw_joint_world *a = malloc((size_t)J * sizeof *a), *b = malloc((size_t)J * sizeof *b);
    double worst = 0.0;
    const int window = count / 10 > 2 ? count / 10 : 2;
    for (int f = window + 1; f < count - window; f++) {
        sw_fk_frame(&got->skeleton, got->values + (size_t)(from + f) * (size_t)got->skeleton.channel_count, a);
        sw_fk_frame(&want->skeleton, want->values + (size_t)(want_from + f) * (size_t)want->skeleton.channel_count, b);
        for (int j = 0; j < J; j++) {
            double d = 0.0;
            for (int k = 0; k < 3; k++) d += pow((double)a[j].position[k] - (double)b[j].position[k], 2);
            worst = fmax(worst, sqrt(d));
        }
    }
    free(a);
    free(b);
    return worst;
}

START_TEST(per_joint_positions_pass_through_synth) {
    /* A model fitted on the Blender-shaped set plays a Blender-shaped level walk at slope 0:
     * every joint lands where the input's cycle frames put it, the position channels of every
     * joint (bone vectors, read as the translation) passing the runtime as they came, on a
     * person whose root travel synthesis scales onto the model's character and back. The
     * runtime keeps channels in floats (2^-24 x 180 deg, x 100 cm levers: ~1e-4 cm); 1e-3 cm. */
    ck_assert_msg(b_setup_error[0] == '\0', "fixture: %s", b_setup_error);
    sw_gen_desc gen = sw_test_small_set(3);
    sw_bvh level, shaped, out;
    ck_assert_int_eq(sw_gen_walk(&gen, 1, 0.0, &level, NULL), SW_OK);
    ck_assert(blender_shape(&level, &shaped));
    ck_assert_msg(max_joint_distance(&shaped, 0, &level, 0, level.frame_count) < 1e-4, "reshaping moved joints");
    sw_level_cycle lc;
    sw_error err;
    ck_assert_int_eq(sw_level_cycle_from_bvh(&shaped, NULL, 1.0, &lc, &err), SW_OK);
    sw_synth_options o = {0};
    o.cycles = 1;
    o.no_ik = 1;
    sw_synth_result res;
    ck_assert_msg(sw_synth(b_model, &shaped, &o, &out, &res, &err) == SW_OK, "%s", err.message);
    double d = max_joint_distance(&out, 0, &shaped, lc.first_frame, lc.frame_count - 1);
    printf("per_joint_positions_pass_through_synth: %d frames, joints within %.2g cm\n", lc.frame_count - 1, d);
    ck_assert_msg(d < 1e-3, "a joint %.3g cm off", d);
    sw_level_cycle_free(&lc);
    sw_bvh_free(&level);
    sw_bvh_free(&shaped);
    sw_bvh_free(&out);
}
END_TEST

START_TEST(cli_synth_of_a_z_up_walk_writes_z_up) {
    /* `slopewalk synth` on Blender's Z-up export (tests/data/blender/zup.bvh, Blender-shaped like
     * the set): it warns, reads the walk as Y up, and writes the result Z up again, so that
     * turned back it is the walk's own cycle at slope 0. */
    ck_assert_msg(b_setup_error[0] == '\0', "fixture: %s", b_setup_error);
    char args[2048], path[300];
    snprintf(path, sizeof path, "%s/zup_out.bvh", b_dir);
    snprintf(args, sizeof args, "synth '%s' '%s/blender/zup.bvh' --slope 0 --cycles 1 --no-ik -o '%s'", b_model_path,
             SW_TEST_DATA_DIR, path);
    ck_assert_int_eq(sw_test_run_cli(args, out_text, sizeof out_text), 0);
    ck_assert_msg(strstr(out_text, "zup.bvh looks Z up"), "%s", out_text);
    sw_bvh got, want;
    sw_error err;
    ck_assert_int_eq(sw_bvh_read_file(path, NULL, &got, &err), SW_OK);
    snprintf(args, sizeof args, "%s/blender/zup.bvh", SW_TEST_DATA_DIR);
    ck_assert_int_eq(sw_bvh_read_file_oriented(args, NULL, SW_UP_UNKNOWN, &want, NULL, &err), SW_OK);
    sw_up_detection d;
    ck_assert_int_eq(sw_bvh_orient(&got, SW_UP_UNKNOWN, &d, &err), SW_OK);
    ck_assert_int_eq(d.axis, SW_UP_Z);
    sw_level_cycle lc;
    ck_assert_int_eq(sw_level_cycle_from_bvh(&want, NULL, 1.0, &lc, &err), SW_OK);
    double dist = max_joint_distance(&got, 0, &want, lc.first_frame, lc.frame_count - 1);
    ck_assert_msg(dist < 1e-3, "a joint %.3g cm off", dist);
    sw_level_cycle_free(&lc);
    sw_bvh_free(&got);
    sw_bvh_free(&want);
}
END_TEST

Suite *sw_synth_suite(void) {
    Suite *s = suite_create("synth");
    TCase *tc = tcase_create("synth");
    tcase_set_timeout(tc, 120);
    tcase_add_unchecked_fixture(tc, setup_model, teardown_model);
    tcase_add_test(tc, slope_0_reproduces_a_treadmill_walk);
    tcase_add_test(tc, slope_0_reproduces_an_overground_walk);
    tcase_add_test(tc, bad_options_are_refused);
    tcase_add_test(tc, frames_follow_the_cycle_and_the_root_travels_on);
    tcase_add_test(tc, extrapolation_is_clamped);
    tcase_add_test(tc, cli_synth);
    tcase_add_loop_test(tc, cli_bad_arguments_exit_2, 0, (int)(sizeof bad_synth_args / sizeof bad_synth_args[0]));
    tcase_add_test(tc, cli_missing_model_and_clamping);
    suite_add_tcase(s, tc);
    TCase *blender = tcase_create("blender-shaped");
    tcase_set_timeout(blender, 120);
    tcase_add_unchecked_fixture(blender, setup_blender_model, teardown_blender_model);
    tcase_add_test(blender, per_joint_positions_pass_through_synth);
    tcase_add_test(blender, cli_synth_of_a_z_up_walk_writes_z_up);
    suite_add_tcase(s, blender);
    TCase *cmu = tcase_create("cmu");
    tcase_set_tags(cmu, SW_TEST_CMU_TAG);
    tcase_set_timeout(cmu, 120);
    tcase_add_unchecked_fixture(cmu, setup_model, teardown_model);
    tcase_add_test(cmu, another_skeleton_is_refused);
    suite_add_tcase(s, cmu);
    return s;
}
