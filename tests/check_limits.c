/*
 * Big inputs (docs/reliability.md, "Resource limits"): what is within the caps is handled,
 * what is over them is refused before anything large is allocated, with a message naming the
 * cap. (The manifest's caps are tested in check_manifest.c, the model loader's in
 * check_model.c.)
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"

Suite *sw_limits_suite(void);

/* A one-joint BVH (3 rotation channels) of `frames` frames, frame f holding f % 7, 1, -2. */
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
 * placements (768 MiB); the gait finder names the cap. */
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
    ck_assert_int_eq(sw_gait_find(&bvh, NULL, &gait, &err), SW_ERROR_LIMIT_EXCEEDED);
    ck_assert_msg(strstr(err.message, "16385 frames x 1024 joints are more than the 16777216 joint placements"),
                  "%s", err.message);
    /* a clip within the cap is computed */
    sw_bvh_free(&bvh);
    wide_skeleton(&bvh, 64, 1000);
    ck_assert_int_eq(sw_fk_bvh(&bvh, &w), SW_OK);
    ck_assert(w[999 * 64 + 63].position[1] == 64.0f); /* 64 unit offsets up, the root's included */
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

Suite *sw_limits_suite(void) {
    Suite *s = suite_create("limits");
    TCase *tc = tcase_create("limits");
    tcase_add_test(tc, bvh_of_two_million_frames_reads);
    tcase_add_test(tc, bvh_over_the_caps_is_refused_at_the_header);
    tcase_add_test(tc, forward_kinematics_cap);
    tcase_add_test(tc, fit_too_big_for_the_pca_is_refused_before_reading_the_clips);
    suite_add_tcase(s, tc);
    return s;
}
