/*
 * Big inputs (docs/reliability.md, "Resource limits"): what is within the caps is handled,
 * what is over them is refused before anything large is allocated, with a message naming the
 * cap. (The manifest's caps are tested in check_manifest.c, the model loader's in
 * check_model.c.)
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"

Suite *sw_limits_suite(void);

/* A one-joint BVH (3 rotation channels) of `frames` frames, frame f holding f % 7, 1, -2, as a
 * NUL-terminated text of *size bytes. */
static char *long_bvh(int frames, size_t *size) {
    const char *head = "HIERARCHY\nROOT hip\n{\n\tOFFSET 0 0 0\n\tCHANNELS 3 Zrotation Xrotation Yrotation\n"
                       "\tEnd Site\n\t{\n\t\tOFFSET 0 1 0\n\t}\n}\nMOTION\n";
    size_t cap = strlen(head) + 64 + (size_t)frames * 8;
    char *text = malloc(cap);
    ck_assert_ptr_nonnull(text);
    size_t n = (size_t)sprintf(text, "%sFrames: %d\nFrame Time: 0.008333\n", head, frames);
    for (int f = 0; f < frames; f++) {
        memcpy(text + n, "0 1 -2\n", 7);
        text[n] = (char)('0' + f % 7);
        n += 7;
    }
    text[n] = '\0'; /* for the tests that edit it as a string; not part of the size */
    *size = n;
    return text;
}

/* Two million frames (4.6 hours at 120 fps): read, within 14 MB of text and 48 MB of values. */
START_TEST(bvh_of_two_million_frames_reads) {
    size_t size;
    char *text = long_bvh(2000000, &size);
    sw_bvh bvh;
    sw_error err;
    ck_assert_msg(sw_bvh_read_memory(text, size, "long.bvh", NULL, &bvh, &err) == SW_OK, "%s", err.message);
    ck_assert_int_eq(bvh.frame_count, 2000000);
    for (int f = 0; f < bvh.frame_count; f += 99991) {
        ck_assert(bvh.values[3 * (size_t)f] == f % 7);
        ck_assert(bvh.values[3 * (size_t)f + 2] == -2.0);
    }
    sw_bvh_free(&bvh);
    free(text);
}
END_TEST

/* Declared sizes over the caps are refused at the header, before any frame is read. */
START_TEST(bvh_over_the_caps_is_refused_at_the_header) {
    size_t size;
    char *text = long_bvh(2, &size);
    sw_bvh bvh;
    sw_error err;
    char *frames = strstr(text, "Frames: 2\n");
    ck_assert_ptr_nonnull(frames);
    /* room for the longer count: the text is rebuilt around it */
    char big[4096];
    snprintf(big, sizeof big, "%.*sFrames: 10000001\n%s", (int)(frames - text), text, frames + strlen("Frames: 2\n"));
    ck_assert_int_eq(sw_bvh_read_memory(big, strlen(big), "long.bvh", NULL, &bvh, &err), SW_ERROR_LIMIT_EXCEEDED);
    ck_assert_ptr_nonnull(strstr(err.message, "over the cap of 10000000"));
    free(text);
}
END_TEST

/* A skeleton of n joints, the root with 6 channels and the others none. */
static void wide_skeleton(sw_bvh *bvh, int joints, int frames) {
    memset(bvh, 0, sizeof *bvh);
    bvh->skeleton.joints = calloc((size_t)joints, sizeof(sw_joint));
    ck_assert_ptr_nonnull(bvh->skeleton.joints);
    bvh->skeleton.joint_count = joints;
    bvh->skeleton.channel_count = 6;
    for (int j = 0; j < joints; j++) {
        sw_joint *jt = &bvh->skeleton.joints[j];
        snprintf(jt->name, sizeof jt->name, "j%d", j);
        jt->parent = j - 1;
        jt->offset[1] = 1.0;
        jt->first_channel = 6;
    }
    bvh->skeleton.joints[0].channel_count = 6;
    bvh->skeleton.joints[0].first_channel = 0;
    for (int c = 0; c < 6; c++) bvh->skeleton.joints[0].channels[c] = (sw_channel_type)c;
    bvh->frame_count = frames;
    bvh->frame_time = 1.0 / 120.0;
    bvh->values = calloc((size_t)frames * 6, sizeof(double));
    ck_assert_ptr_nonnull(bvh->values);
}

/* Forward kinematics of a whole clip is capped at SW_FK_MAX_PLACEMENTS frame x joint
 * placements (768 MiB). The gait finder places one frame at a time (60 bytes a frame kept), so
 * the same clip is no limit for it: it gets to the contact search, which finds no step in a
 * clip that stands still. */
START_TEST(forward_kinematics_cap) {
    sw_bvh bvh;
    int joints = SW_BVH_MAX_JOINTS, frames = (int)(SW_FK_MAX_PLACEMENTS / (size_t)joints) + 1;
    wide_skeleton(&bvh, joints, frames);
    sw_joint_world *w = NULL;
    ck_assert_int_eq(sw_fk_bvh(&bvh, &w), SW_ERROR_LIMIT_EXCEEDED);
    ck_assert_ptr_null(w);
    snprintf(bvh.skeleton.joints[joints - 1].name, SW_NAME_MAX, "RightFoot");
    snprintf(bvh.skeleton.joints[joints - 2].name, SW_NAME_MAX, "LeftFoot");
    sw_gait gait;
    sw_error err;
    ck_assert_int_eq(sw_gait_find(&bvh, NULL, &gait, &err), SW_ERROR_FRAME_MISMATCH);
    ck_assert_msg(strstr(err.message, "found 0 right-foot contacts"), "%s", err.message);
    /* a clip within the cap is computed */
    sw_bvh_free(&bvh);
    wide_skeleton(&bvh, 64, 1000);
    ck_assert_int_eq(sw_fk_bvh(&bvh, &w), SW_OK);
    ck_assert(w[999 * 64 + 63].position[1] == 63.0f); /* 63 unit offsets up from the root at 0 */
    free(w);
    sw_bvh_free(&bvh);
}
END_TEST

/* The fit refuses a design too big for its PCA right after the manifest and the first file,
 * before reading the clips: the data matrix's cap and the eigenproblem's. */
START_TEST(fit_too_big_for_the_pca_is_refused_before_reading_the_clips) {
    char dir[256], walk[512], manifest[512];
    ck_assert_ptr_nonnull(sw_test_temp_dir(dir, sizeof dir));
    snprintf(walk, sizeof walk, "%s/walk.bvh", dir);
    snprintf(manifest, sizeof manifest, "%s/manifest.tsv", dir);
    sw_gen_desc g = {0};
    g.people = 1;
    g.duration_s = 2.0;
    sw_bvh bvh;
    sw_error err;
    ck_assert_int_eq(sw_gen_walk(&g, 0, 0.0, &bvh, NULL), SW_OK);
    ck_assert_int_eq(sw_bvh_write_file(&bvh, walk, NULL, &err), SW_OK);
    sw_bvh_free(&bvh);
    const struct {
        int people, frames;
        const char *says;
    } cases[] = {
        {1000, 1024, "2000 samples x 1024 frames x 66 channels are more than the PCA's cap of 134217728 values"},
        {2500, 100, "5000 samples of 6600 values need a 5000 x 5000 eigenproblem"},
    };
    for (int c = 0; c < 2; c++) {
        FILE *f = fopen(manifest, "w");
        ck_assert_ptr_nonnull(f);
        fprintf(f, "subject\tslope_deg\tpath\n");
        for (int p = 0; p < cases[c].people; p++) fprintf(f, "s%d\t0\twalk.bvh\ns%d\t10\twalk.bvh\n", p, p);
        fclose(f);
        sw_fit_options o = {0};
        o.frames = cases[c].frames;
        sw_fit fit;
        ck_assert_int_eq(sw_fit_run(manifest, &o, &fit, &err), SW_ERROR_LIMIT_EXCEEDED);
        ck_assert_msg(strstr(err.message, cases[c].says), "%s", err.message);
        ck_assert_str_eq(err.file, manifest);
    }
    ck_assert_int_eq(sw_test_remove_dir(dir), 0);
}
END_TEST

/* ---- the runtime at the edges of its inputs (what fuzz_bind found) ------------------------ */

static struct {
    sw_model *model;
    sw_level_cycle cycle;
} rt;

static void runtime_setup(void) {
    sw_gen_desc gen = sw_test_small_set(7);
    sw_test_fit_model(&gen, NULL, &rt.model);
    sw_test_level_cycle(&gen, 0, 0.0, &rt.cycle);
}

static void runtime_teardown(void) {
    sw_model_destroy(rt.model);
    sw_level_cycle_free(&rt.cycle);
}

/* The binding's caps: a rate so small that the cycle lasts longer than SW_WALK_MAX_DURATION (a
 * denormal rate made the state's cycle duration infinite), a ground speed or a value beyond
 * SW_WALK_MAX_VALUE (FLT_MAX - -FLT_MAX overflows the interpolation); just inside, it binds. */
START_TEST(walk_caps) {
    const size_t n = (size_t)rt.cycle.frame_count * (size_t)rt.cycle.channel_count;
    float *values = malloc(n * sizeof *values);
    ck_assert_ptr_nonnull(values);
    memcpy(values, rt.cycle.values, n * sizeof *values);
    const double seconds = (double)(rt.cycle.frame_count - 1);
    const struct {
        float rate, ground_speed, value;
        sw_result expected;
    } cases[] = {
        {1e-40f, 0.0f, 1.0f, SW_ERROR_INVALID_ARGUMENT},
        {(float)(seconds / 3601.0), 0.0f, 1.0f, SW_ERROR_INVALID_ARGUMENT},
        {(float)(seconds / 3599.0), 0.0f, 1.0f, SW_OK},
        {120.0f, 1e31f, 1.0f, SW_ERROR_INVALID_ARGUMENT},
        {120.0f, 1e29f, 1.0f, SW_OK},
        {120.0f, 0.0f, 3e30f, SW_ERROR_INVALID_ARGUMENT},
        {120.0f, 0.0f, -1e30f, SW_OK},
        {120.0f, 0.0f, NAN, SW_ERROR_NON_FINITE},
    };
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        values[7] = cases[c].value;
        sw_walk_desc wd = sw_level_cycle_walk_desc(&rt.cycle);
        wd.cycle = values;
        wd.frame_rate = cases[c].rate;
        wd.ground_speed = cases[c].ground_speed;
        sw_walk *walk = NULL;
        sw_result r = sw_walk_create(rt.model, &wd, &walk);
        ck_assert_msg(r == cases[c].expected, "case %zu: %s", c, sw_result_string(r));
        if (walk) {
            /* what binds plays: the state's numbers stay finite */
            sw_character_desc cd = {0};
            cd.walk = walk;
            sw_character *ch;
            ck_assert_int_eq(sw_character_create(rt.model, &cd, &ch), SW_OK);
            sw_character_update(ch, 1.0f / 60.0f, 15.0f);
            sw_character_state st;
            sw_character_get_state(ch, &st);
            ck_assert(isfinite(st.cycle_duration) && isfinite(st.root_speed) && isfinite(st.time_scale));
            sw_character_destroy(ch);
            sw_walk_destroy(walk);
        }
    }
    free(values);
}
END_TEST

/* Angles far beyond a turn (a cycle value of 1e12 degrees) go through the quaternion output
 * without the fast sine's cast overflowing, and come out as the rotation by that many degrees. */
START_TEST(huge_angles_give_the_right_quaternion) {
    const size_t C = (size_t)rt.cycle.channel_count, n = (size_t)rt.cycle.frame_count * C;
    float *values = malloc(n * sizeof *values);
    memcpy(values, rt.cycle.values, n * sizeof *values);
    /* the first joint with exactly one rotation channel about X, else the root's rotations */
    sw_model_joint joint;
    int j = -1, channel = -1;
    sw_model_info info;
    sw_model_get_info(rt.model, &info);
    for (int k = 0; k < info.joint_count && j < 0; k++) {
        ck_assert_int_eq(sw_model_get_joint(rt.model, k, &joint), SW_OK);
        for (int c = 0; c < joint.channel_count; c++)
            if (joint.channels[c] == 3 && joint.channel_count == 3) {
                j = k;
                channel = joint.first_channel + c;
            }
    }
    ck_assert_int_ge(j, 0);
    const float huge = 1e12f; /* 999999995904 in float, 144 modulo 720 */
    for (int f = 0; f < rt.cycle.frame_count; f++) {
        for (int c = 0; c < joint.channel_count; c++) values[(size_t)f * C + (size_t)joint.first_channel + (size_t)c] = 0.0f;
        values[(size_t)f * C + (size_t)channel] = huge;
    }
    sw_walk_desc wd = sw_level_cycle_walk_desc(&rt.cycle);
    wd.cycle = values;
    sw_character_desc cd = {0};
    cd.bind = &wd;
    sw_character *ch;
    ck_assert_int_eq(sw_character_create(rt.model, &cd, &ch), SW_OK);
    float *q = malloc(4 * (size_t)info.joint_count * sizeof *q), root[3];
    ck_assert_int_eq(sw_character_pose_quat(ch, q, 4 * (size_t)info.joint_count, root), SW_OK);
    double half = 0.5 * fmod((double)huge, 720.0) * M_PI / 180.0;
    double w = cos(half), x = sin(half);
    if (w < 0.0) { /* either sign is the same rotation */
        w = -w;
        x = -x;
    }
    const float *got = q + 4 * j;
    double sign = got[3] < 0.0f ? -1.0 : 1.0;
    ck_assert_msg(fabs(sign * got[0] - x) < 1e-6 && fabs(got[1]) < 1e-6 && fabs(got[2]) < 1e-6 &&
                      fabs(sign * got[3] - w) < 1e-6,
                  "joint %d: (%g %g %g %g), want (%g 0 0 %g)", j, (double)got[0], (double)got[1], (double)got[2],
                  (double)got[3], x, w);
    sw_character_destroy(ch);
    free(q);
    free(values);
}
END_TEST

/* The fixture's cycle resampled to n frames over the same duration (linear interpolation). */
static float *resampled(int n, float *rate) {
    const int N = rt.cycle.frame_count;
    const size_t C = (size_t)rt.cycle.channel_count;
    float *v = malloc((size_t)n * C * sizeof *v);
    ck_assert_ptr_nonnull(v);
    for (int f = 0; f < n; f++) {
        double t = (double)f * (N - 1) / (n - 1);
        int i = (int)t < N - 1 ? (int)t : N - 2;
        double u = t - i;
        for (size_t c = 0; c < C; c++)
            v[(size_t)f * C + c] = (float)((1 - u) * rt.cycle.values[(size_t)i * C + c] + u * rt.cycle.values[(size_t)(i + 1) * C + c]);
    }
    *rate = (float)(rt.cycle.frame_rate * (n - 1) / (N - 1));
    return v;
}

static size_t asked_total;
static int asked_count;
static void *asked_alloc(size_t size, void *user) {
    (void)user;
    asked_total += size;
    asked_count++;
    return malloc(size);
}
static void asked_free(void *p, void *user) {
    (void)user;
    free(p);
}

/* A cycle of SW_WALK_MAX_FRAMES frames binds, in the memory sw_walk_memory_size states (and
 * the binding asks for exactly that); one frame more is refused. */
START_TEST(longest_cycle_binds_in_stated_memory) {
    float rate;
    float *v = resampled(SW_WALK_MAX_FRAMES + 1, &rate);
    size_t bytes = 0, scratch = 0;
    ck_assert_int_eq(sw_walk_memory_size(rt.model, SW_WALK_MAX_FRAMES, &bytes, &scratch), SW_OK);
    ck_assert_int_eq(sw_walk_memory_size(rt.model, SW_WALK_MAX_FRAMES + 1, &bytes, &scratch), SW_ERROR_INVALID_ARGUMENT);
    sw_walk_desc wd = sw_level_cycle_walk_desc(&rt.cycle);
    wd.cycle = v;
    wd.frame_count = SW_WALK_MAX_FRAMES + 1;
    wd.frame_rate = rate;
    sw_walk *walk = NULL;
    ck_assert_int_eq(sw_walk_create(rt.model, &wd, &walk), SW_ERROR_INVALID_ARGUMENT);
    free(v);
    v = resampled(SW_WALK_MAX_FRAMES, &rate);
    wd.cycle = v;
    wd.frame_count = SW_WALK_MAX_FRAMES;
    wd.frame_rate = rate;
    ck_assert_int_eq(sw_walk_memory_size(rt.model, SW_WALK_MAX_FRAMES, &bytes, &scratch), SW_OK);
    fprintf(stderr, "limits: a %d-frame cycle of %d channels binds in a %zu-byte walk and a %zu-byte scratch block\n",
            SW_WALK_MAX_FRAMES, rt.cycle.channel_count, bytes, scratch);
    wd.allocator = (sw_allocator){asked_alloc, asked_free, NULL};
    ck_assert_int_eq(sw_walk_create(rt.model, &wd, &walk), SW_OK);
    ck_assert_int_eq(asked_count, 2);
    ck_assert_uint_eq(asked_total, bytes + scratch);
    sw_walk_info info;
    sw_walk_get_info(walk, &info);
    ck_assert_int_eq(info.frame_count, SW_WALK_MAX_FRAMES);
    sw_walk_destroy(walk);
    free(v);
}
END_TEST

/* A clip captured so fast that one gait cycle has more frames than the runtime binds (a
 * generated walk at 1000 fps, each frame interpolated into eight: about 8,000 per cycle):
 * synth says which cap and what to do. */
START_TEST(synth_names_the_cycle_cap) {
    sw_gen_desc g = sw_test_small_set(7);
    g.duration_s = 3.0;
    g.fps = 1000.0;
    sw_bvh slow, fast;
    sw_error err;
    ck_assert_int_eq(sw_gen_walk(&g, 0, 0.0, &slow, NULL), SW_OK);
    const int C = slow.skeleton.channel_count, F = 8 * (slow.frame_count - 1) + 1;
    ck_assert_int_eq(sw_bvh_create(&slow.skeleton, F, slow.frame_time / 8.0, &fast), SW_OK);
    for (int f = 0; f < F; f++) {
        int i = f / 8 < slow.frame_count - 1 ? f / 8 : slow.frame_count - 2;
        double u = (f - 8.0 * i) / 8.0;
        for (int c = 0; c < C; c++)
            fast.values[(size_t)f * C + c] = (1 - u) * slow.values[(size_t)i * C + c] + u * slow.values[(size_t)(i + 1) * C + c];
    }
    sw_level_cycle cycle;
    ck_assert_int_eq(sw_level_cycle_from_bvh(&fast, NULL, 1.0, &cycle, &err), SW_OK);
    ck_assert_int_gt(cycle.frame_count, SW_WALK_MAX_FRAMES);
    sw_level_cycle_free(&cycle);
    sw_synth_options o = {0};
    o.slope = 10.0;
    o.name = "fast.bvh";
    sw_bvh out;
    sw_synth_result res;
    ck_assert_int_eq(sw_synth(rt.model, &fast, &o, &out, &res, &err), SW_ERROR_LIMIT_EXCEEDED);
    ck_assert_msg(strstr(err.message, "more than the runtime binds (SW_WALK_MAX_FRAMES, 4096); resample the clip"), "%s",
                  err.message);
    ck_assert_str_eq(err.file, "fast.bvh");
    sw_bvh_free(&slow);
    sw_bvh_free(&fast);
}
END_TEST

Suite *sw_limits_suite(void) {
    Suite *s = suite_create("limits");
    TCase *tc = tcase_create("limits");
    tcase_add_test(tc, bvh_of_two_million_frames_reads);
    tcase_add_test(tc, bvh_over_the_caps_is_refused_at_the_header);
    tcase_add_test(tc, forward_kinematics_cap);
    tcase_add_test(tc, fit_too_big_for_the_pca_is_refused_before_reading_the_clips);
    suite_add_tcase(s, tc);
    TCase *runtime = tcase_create("runtime");
    tcase_add_unchecked_fixture(runtime, runtime_setup, runtime_teardown);
    tcase_add_test(runtime, walk_caps);
    tcase_add_test(runtime, huge_angles_give_the_right_quaternion);
    tcase_add_test(runtime, longest_cycle_binds_in_stated_memory);
    tcase_add_test(runtime, synth_names_the_cycle_cap);
    suite_add_tcase(s, runtime);
    return s;
}
