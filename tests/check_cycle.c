/* Gait cycles: foot names, leg weights, contacts against the generator's truth at several
 * slopes, the no-cycle error, the medoid, and the real CMU captures. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"

Suite *sw_cycle_suite(void);

/* --- names and weights -------------------------------------------------------------------- */

START_TEST(feet_found_by_common_names) {
    static const char *const names[] = {"Hips", "mixamorig:LeftFoot", "rfoot", "RightAnkle", "Spine"};
    sw_joint j[5];
    memset(j, 0, sizeof j);
    for (int i = 0; i < 5; i++) {
        strcpy(j[i].name, names[i]);
        j[i].parent = i - 1;
    }
    sw_skeleton s = {5, 0, j};
    /* "rfoot" is rFoot in any case; it wins over RightAnkle, which comes later in the list */
    ck_assert_int_eq(sw_skeleton_find_foot(&s, 1), 2);
    ck_assert_int_eq(sw_skeleton_find_foot(&s, 0), 1); /* the namespace prefix is ignored */
    strcpy(j[2].name, "thigh");
    ck_assert_int_eq(sw_skeleton_find_foot(&s, 1), 3);
    strcpy(j[3].name, "shin");
    ck_assert_int_eq(sw_skeleton_find_foot(&s, 1), -1);
    ck_assert_int_eq(sw_skeleton_find_foot(NULL, 1), -1);
}
END_TEST

START_TEST(leg_weights_of_the_standard_character) {
    sw_skeleton s;
    ck_assert_int_eq(sw_gen_standard_skeleton(&s), SW_OK);
    int rf = sw_skeleton_find_foot(&s, 1), lf = sw_skeleton_find_foot(&s, 0);
    ck_assert_int_eq(rf, sw_skeleton_find_joint(&s, "RightFoot"));
    ck_assert_int_eq(lf, sw_skeleton_find_joint(&s, "LeftFoot"));
    double w[66];
    ck_assert_int_eq(sw_leg_weights(&s, rf, lf, w), SW_OK);
    static const char *const legs[] = {"LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToe",
                                       "RightUpLeg", "RightLeg", "RightFoot", "RightToe"};
    double total = 0;
    for (int c = 0; c < 66; c++) total += w[c];
    ck_assert_double_eq(total, 8 * 3); /* 8 leg joints x 3 rotations, nothing else */
    for (int i = 0; i < 8; i++) {
        const sw_joint *j = &s.joints[sw_skeleton_find_joint(&s, legs[i])];
        for (int c = 0; c < 3; c++) ck_assert_double_eq(w[j->first_channel + c], 1.0);
    }
    for (int c = 0; c < 6; c++) ck_assert_double_eq(w[c], 0.0); /* the root */
    ck_assert_int_eq(sw_leg_weights(&s, 0, lf, w), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_leg_weights(&s, rf, 99, w), SW_ERROR_INVALID_ARGUMENT);
    sw_skeleton_free(&s);
}
END_TEST

/* --- contacts on the generator ------------------------------------------------------------ */

static const double slopes[] = {-10, 0, 5, 10, 20};

/* The generator's true contacts are the heel strikes of the real curves its legs are fitted
 * to (phase 0, where force plates put them), not a kinematic event of its body: on the
 * standard character's proportions the foot's touchdown lies a few frames from that instant,
 * the more so the steeper the descent (docs/cycles.md). So the detector is held to the
 * accuracy of kinematic heel-strike detection against force plates (Zeni et al. 2008 report
 * errors up to about 50 ms): on the level and uphill every contact found lies within 7 frames
 * (58 ms at 120 fps; measured at most 6) of a true one. Downhill the foot lands flat, and for
 * some people the generated foot is down well before the real heel strike: there the detector
 * is held to 15 frames (measured at most 13 at -10 deg); at -20 deg and steeper it fires at
 * the furthest-forward frame, 0.1-0.15 s early (docs/cycles.md), so those slopes are left out
 * here and the fit takes the known contacts. Every true contact is found, unless it lies
 * within 0.4 s of the clip's start (its swing, which the method needs to see, is not in the
 * clip) or 0.15 s of its end (the refinement looks up to 0.08 s on); contacts found in that
 * last 0.15 s are not judged either (the walking direction there is read from a window
 * shifted inside the clip, and a treadmill walker's surge can fake a peak). */
START_TEST(generator_contacts_found) {
    double slope = slopes[_i];
    int worst = 0;
    for (int person = 0; person < 6; person += 2) {
        sw_gen_desc d;
        memset(&d, 0, sizeof d);
        d.duration_s = 8;
        sw_bvh b;
        sw_gen_contacts truth;
        ck_assert_int_eq(sw_gen_walk(&d, person, slope, &b, &truth), SW_OK);
        sw_gait g;
        sw_error err;
        sw_cycle_options o = {0};
        o.name = "gen";
        ck_assert_msg(sw_gait_find(&b, &o, &g, &err) == SW_OK, "%s", err.message);
        ck_assert_int_eq(g.first_frame, 0); /* nothing to skip in a generated walk */
        const int bound = slope < 0 ? 15 : 7;
        for (int k = 0; k < g.contact_count; k++) {
            if (g.contacts[k] > b.frame_count - 0.15 * 120) continue;
            int best = 1 << 20;
            for (int i = 0; i < truth.count; i++)
                if (abs(g.contacts[k] - truth.frames[i]) < abs(best)) best = g.contacts[k] - truth.frames[i];
            ck_assert_msg(abs(best) <= bound, "slope %g person %d: contact %d is %d frames from the truth",
                          slope, person, g.contacts[k], best);
            if (abs(best) > worst) worst = abs(best);
        }
        for (int i = 0; i < truth.count; i++) {
            int f = truth.frames[i], found = 0;
            if (f < 0.4 * 120 || f > b.frame_count - 0.15 * 120) continue;
            for (int k = 0; k < g.contact_count; k++) found |= abs(g.contacts[k] - f) <= bound;
            ck_assert_msg(found, "slope %g person %d: true contact %d not found", slope, person, f);
        }
        /* the left foot too (its truth is not given; it falls between the right contacts) */
        ck_assert_int_ge(g.left_contact_count, g.contact_count - 1);
        sw_gait_free(&g);
        sw_gen_contacts_free(&truth);
        sw_bvh_free(&b);
    }
    fprintf(stderr, "cycle: slope %+g: worst contact error %d frames\n", slope, worst);
}
END_TEST

/* Known contacts replace the right foot's detection, are refused when they are not frames of
 * the clip in order, and are read from the file the generator writes beside a clip. */
START_TEST(known_contacts_replace_detection) {
    sw_gen_desc d;
    memset(&d, 0, sizeof d);
    d.duration_s = 4;
    sw_bvh b;
    sw_gen_contacts truth;
    ck_assert_int_eq(sw_gen_walk(&d, 2, -20, &b, &truth), SW_OK);
    sw_gait g;
    sw_error err;
    sw_cycle_options o = {0};
    o.right_contacts = truth.frames;
    o.right_contact_count = truth.count;
    ck_assert_int_eq(sw_gait_find(&b, &o, &g, &err), SW_OK);
    ck_assert_int_eq(g.contact_count, truth.count);
    for (int k = 0; k < truth.count; k++) ck_assert_int_eq(g.contacts[k], truth.frames[k]);
    ck_assert_int_ge(g.left_contact_count, 1); /* still detected */
    sw_gait_free(&g);
    int bad[3] = {10, 5, 20};
    o.right_contacts = bad;
    o.right_contact_count = 3;
    ck_assert_int_eq(sw_gait_find(&b, &o, &g, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_msg(strstr(err.message, "known contact 1"), "%s", err.message);
    bad[1] = b.frame_count;
    ck_assert_int_eq(sw_gait_find(&b, &o, &g, &err), SW_ERROR_INVALID_ARGUMENT);
    o.right_contacts = NULL;
    ck_assert_int_eq(sw_gait_find(&b, &o, &g, &err), SW_ERROR_INVALID_ARGUMENT);

    /* the file beside a clip: absent is no error; the generator's format reads back */
    char dir[256], path[512], side[600];
    ck_assert_ptr_nonnull(sw_test_temp_dir(dir, sizeof dir));
    snprintf(path, sizeof path, "%s/walk.bvh", dir);
    int *frames = NULL, count = -1;
    ck_assert_int_eq(sw_gait_contacts_read(path, &frames, &count, &err), SW_OK);
    ck_assert_int_eq(count, 0);
    ck_assert_ptr_null(frames);
    snprintf(side, sizeof side, "%s.contacts", path);
    FILE *f = fopen(side, "w");
    ck_assert_ptr_nonnull(f);
    fprintf(f, "# true right-foot contact (heel strike) frames\n12\n130\r\n248\n");
    fclose(f);
    ck_assert_int_eq(sw_gait_contacts_read(path, &frames, &count, &err), SW_OK);
    ck_assert_int_eq(count, 3);
    ck_assert_int_eq(frames[0], 12);
    ck_assert_int_eq(frames[2], 248);
    free(frames);
    static const char *const broken[] = {"12\n12\n", "12\nx\n", "-1\n", "12 13\n"};
    for (int i = 0; i < 4; i++) {
        f = fopen(side, "w");
        ck_assert_ptr_nonnull(f);
        fputs(broken[i], f);
        fclose(f);
        ck_assert_int_eq(sw_gait_contacts_read(path, &frames, &count, &err), SW_ERROR_BAD_NUMBER);
        ck_assert_int_gt(err.line, 0);
        ck_assert_ptr_null(frames);
    }
    ck_assert_int_eq(sw_test_remove_dir(dir), 0);
    sw_gen_contacts_free(&truth);
    sw_bvh_free(&b);
}
END_TEST

START_TEST(no_complete_cycle_is_an_error) {
    sw_gen_desc d;
    memset(&d, 0, sizeof d);
    d.duration_s = 2;
    sw_bvh b;
    ck_assert_int_eq(sw_gen_walk(&d, 3, 10, &b, NULL), SW_OK);
    b.frame_count = 100; /* 0.83 s, less than a cycle: at most one contact */
    sw_gait g;
    sw_error err;
    sw_cycle_options o = {0};
    o.name = "p3_10.bvh";
    ck_assert_int_eq(sw_gait_find(&b, &o, &g, &err), SW_ERROR_FRAME_MISMATCH);
    ck_assert_str_eq(err.file, "p3_10.bvh");
    ck_assert_msg(strstr(err.message, "right-foot contact") && strstr(err.message, "a cycle needs 2"), "%s",
                  err.message);
    ck_assert_ptr_null(g.contacts);
    sw_bvh_free(&b);
}
END_TEST

START_TEST(explicit_foot_names_and_bad_options) {
    sw_gen_desc d;
    memset(&d, 0, sizeof d);
    d.duration_s = 4;
    sw_bvh b;
    ck_assert_int_eq(sw_gen_walk(&d, 1, 0, &b, NULL), SW_OK);
    sw_gait g, h;
    sw_error err;
    sw_cycle_options o = {0};
    ck_assert_int_eq(sw_gait_find(&b, NULL, &g, &err), SW_OK);
    o.right_foot = "RightFoot";
    o.left_foot = "LeftFoot";
    o.first_frame = -1;
    ck_assert_int_eq(sw_gait_find(&b, &o, &h, &err), SW_OK);
    ck_assert_int_eq(g.contact_count, h.contact_count);
    for (int k = 0; k < g.contact_count; k++) ck_assert_int_eq(g.contacts[k], h.contacts[k]);
    sw_gait_free(&h);
    /* the explicit name wins: the toe instead of the foot still walks, a little later */
    o.right_foot = "RightToe";
    ck_assert_int_eq(sw_gait_find(&b, &o, &h, &err), SW_OK);
    ck_assert_int_eq(h.right_foot, sw_skeleton_find_joint(&b.skeleton, "RightToe"));
    sw_gait_free(&h);
    o.right_foot = "NoSuchJoint";
    ck_assert_int_eq(sw_gait_find(&b, &o, &h, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_msg(strstr(err.message, "NoSuchJoint") != NULL, "%s", err.message);
    o.right_foot = NULL;
    o.first_frame = b.frame_count;
    ck_assert_int_eq(sw_gait_find(&b, &o, &h, &err), SW_ERROR_INVALID_ARGUMENT);
    /* an explicit start: frames before it are not looked at */
    o.first_frame = 200;
    ck_assert_int_eq(sw_gait_find(&b, &o, &h, &err), SW_OK);
    ck_assert_int_eq(h.first_frame, 200);
    ck_assert_int_gt(h.contacts[0], 200);
    sw_gait_free(&h);
    sw_gait_free(&g);
    sw_gait_free(&g); /* freeing twice is allowed */
    ck_assert_int_eq(sw_gait_find(NULL, NULL, &h, &err), SW_ERROR_INVALID_ARGUMENT);
    sw_bvh_free(&b);
}
END_TEST

START_TEST(medoid_avoids_the_odd_cycle) {
    sw_gen_desc d;
    memset(&d, 0, sizeof d);
    d.duration_s = 6;
    sw_bvh b;
    ck_assert_int_eq(sw_gen_walk(&d, 2, 5, &b, NULL), SW_OK);
    sw_gait g;
    sw_error err;
    ck_assert_int_eq(sw_gait_find(&b, NULL, &g, &err), SW_OK);
    ck_assert_int_ge(g.contact_count, 4);
    int rep;
    ck_assert_int_eq(sw_gait_representative(&b, &g, NULL, &rep, &err), SW_OK);
    ck_assert_int_ge(rep, 0);
    ck_assert_int_lt(rep, g.contact_count - 1);
    /* bend the right knee 40 degrees more through the representative cycle: it becomes the
     * odd one out, and another cycle is chosen */
    const sw_joint *knee = &b.skeleton.joints[sw_skeleton_find_joint(&b.skeleton, "RightLeg")];
    for (int f = g.contacts[rep]; f <= g.contacts[rep + 1]; f++)
        b.values[(size_t)f * 66 + (size_t)knee->first_channel + 1] += 40.0;
    int again;
    ck_assert_int_eq(sw_gait_representative(&b, &g, NULL, &again, &err), SW_OK);
    ck_assert_int_ne(again, rep);
    /* a change in an arm (weight 0) changes nothing */
    double *w = malloc(66 * sizeof *w);
    ck_assert_int_eq(sw_leg_weights(&b.skeleton, g.right_foot, g.left_foot, w), SW_OK);
    int with_w;
    ck_assert_int_eq(sw_gait_representative(&b, &g, w, &with_w, &err), SW_OK);
    ck_assert_int_eq(with_w, again);
    free(w);
    /* too few contacts */
    g.contact_count = 1;
    ck_assert_int_eq(sw_gait_representative(&b, &g, NULL, &rep, &err), SW_ERROR_FRAME_MISMATCH);
    g.contact_count = 2;
    ck_assert_int_eq(sw_gait_representative(&b, &g, NULL, &rep, &err), SW_OK);
    ck_assert_int_eq(rep, 0);
    sw_gait_free(&g);
    sw_bvh_free(&b);
}
END_TEST

/* --- the real captures -------------------------------------------------------------------- */

static int load_cmu(const char *name, sw_bvh *bvh) {
    char path[1024];
    if (!sw_test_cmu_path(name, path, sizeof path)) {
        sw_test_skip("cycles on CMU files", "../shared/data/cmu is absent");
        return 0;
    }
    sw_error err;
    ck_assert_msg(sw_bvh_read_file(path, NULL, bvh, &err) == SW_OK, "%s: %s", path, err.message);
    return 1;
}

/* Every walk: the T-pose skipped, at least one complete cycle, every cycle 0.8-1.5 s (the
 * range of adult walking cadence, about 80-150 strides per minute). */
START_TEST(cmu_walks_have_plausible_cycles) {
    const char *name = sw_test_cmu_walks[_i];
    sw_bvh b;
    if (!load_cmu(name, &b)) return;
    sw_gait g;
    sw_error err;
    sw_cycle_options o = {0};
    o.name = name;
    ck_assert_msg(sw_gait_find(&b, &o, &g, &err) == SW_OK, "%s: %s", name, err.message);
    ck_assert_int_ge(g.first_frame, 1); /* frame 0 is the T-pose */
    ck_assert_int_ge(g.contact_count, 2);
    fprintf(stderr, "cycle: %s: first frame %d, contacts", name, g.first_frame);
    for (int k = 0; k < g.contact_count; k++) fprintf(stderr, " %d", g.contacts[k]);
    fprintf(stderr, ", cycles");
    for (int k = 1; k < g.contact_count; k++) {
        double dur = (g.contacts[k] - g.contacts[k - 1]) * b.frame_time;
        fprintf(stderr, " %.3f s", dur);
        ck_assert_msg(dur >= 0.8 && dur <= 1.5, "%s: cycle %d lasts %.3f s", name, k - 1, dur);
    }
    int rep;
    ck_assert_int_eq(sw_gait_representative(&b, &g, NULL, &rep, &err), SW_OK);
    fprintf(stderr, ", medoid %d\n", rep);
    if (strcmp(name, "35_01") == 0) {
        ck_assert_int_ge(g.contact_count - 1, 2);
        ck_assert_int_le(g.contact_count - 1, 3);
    }
    /* left contacts fall between right ones (walking alternates the feet) */
    ck_assert_int_ge(g.left_contact_count, 1);
    sw_gait_free(&g);
    sw_bvh_free(&b);
}
END_TEST

/* The run, the uneven ground and the other skeleton must not crash; what they give is
 * printed (and recorded in docs/cycles.md). */
START_TEST(cmu_other_clips_do_not_crash) {
    static const char *const names[] = {"35_17", "36_01", "131_01_max"};
    const char *name = names[_i];
    sw_bvh b;
    if (!load_cmu(name, &b)) return;
    sw_gait g;
    sw_error err;
    sw_cycle_options o = {0};
    o.name = name;
    sw_result r = sw_gait_find(&b, &o, &g, &err);
    ck_assert(r == SW_OK || r == SW_ERROR_FRAME_MISMATCH);
    if (r != SW_OK) {
        fprintf(stderr, "cycle: %s: %s\n", name, err.message);
    } else {
        fprintf(stderr, "cycle: %s: feet %s/%s, first frame %d, contacts", name,
                b.skeleton.joints[g.right_foot].name, b.skeleton.joints[g.left_foot].name, g.first_frame);
        for (int k = 0; k < g.contact_count; k++) fprintf(stderr, " %d", g.contacts[k]);
        fprintf(stderr, ", cycles");
        for (int k = 1; k < g.contact_count; k++)
            fprintf(stderr, " %.3f s", (g.contacts[k] - g.contacts[k - 1]) * b.frame_time);
        int rep;
        ck_assert_int_eq(sw_gait_representative(&b, &g, NULL, &rep, &err), SW_OK);
        fprintf(stderr, ", medoid %d\n", rep);
    }
    if (_i == 2) { /* the 3ds Max skeleton's feet are its ankles */
        ck_assert_int_eq(sw_skeleton_find_foot(&b.skeleton, 1), sw_skeleton_find_joint(&b.skeleton, "RightAnkle"));
        ck_assert_int_eq(sw_skeleton_find_foot(&b.skeleton, 0), sw_skeleton_find_joint(&b.skeleton, "LeftAnkle"));
    }
    sw_gait_free(&g);
    sw_bvh_free(&b);
}
END_TEST

Suite *sw_cycle_suite(void) {
    Suite *s = suite_create("cycle");
    TCase *tc = tcase_create("basics");
    tcase_add_test(tc, feet_found_by_common_names);
    tcase_add_test(tc, leg_weights_of_the_standard_character);
    tcase_add_test(tc, no_complete_cycle_is_an_error);
    tcase_add_test(tc, explicit_foot_names_and_bad_options);
    tcase_add_test(tc, medoid_avoids_the_odd_cycle);
    tcase_add_test(tc, known_contacts_replace_detection);
    suite_add_tcase(s, tc);
    TCase *gen = tcase_create("generator");
    tcase_add_loop_test(gen, generator_contacts_found, 0, (int)(sizeof slopes / sizeof slopes[0]));
    suite_add_tcase(s, gen);
    TCase *cmu = tcase_create("cmu");
    tcase_set_tags(cmu, SW_TEST_CMU_TAG);
    tcase_add_loop_test(cmu, cmu_walks_have_plausible_cycles, 0, 10);
    tcase_add_loop_test(cmu, cmu_other_clips_do_not_crash, 0, 3);
    suite_add_tcase(s, cmu);
    return s;
}
