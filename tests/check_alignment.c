/* Alignment (docs/alignment.md): the gait events against the generator's own feet, binding
 * repeats the fit's registration for every method, the engine's events override the detected
 * ones, and bad events get their result code. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fit/align.h"
#include "gait_events.h"
#include "test_util.h"

Suite *sw_alignment_suite(void);

enum { METHODS = SW_ALIGN_COUNT };

/* One small generated set (3 people x 0, 10, 20 deg x 6 s), fitted once per alignment method
 * with one cycle per clip (the medoid), so that each level sample is exactly the cycle an
 * engine would bind. */
static char dir[64], manifest[128];
static sw_fit fits[METHODS];
static sw_model *models[METHODS];
static int fixture_ok;

static void setup(void) {
    static const double slopes[] = {0.0, 10.0, 20.0};
    sw_gen_desc d = {0};
    d.seed = 77;
    d.people = 3;
    d.slope_count = 3;
    d.slopes_deg = slopes;
    d.duration_s = 6;
    sw_error err;
    if (!sw_test_temp_dir(dir, sizeof dir)) return;
    snprintf(manifest, sizeof manifest, "%s/manifest.tsv", dir);
    if (sw_gen_write_set(&d, dir, NULL, &err) != SW_OK) return;
    for (int a = 0; a < METHODS; a++) {
        sw_fit_options o = {0};
        o.alignment = (sw_fit_alignment)(a + 1);
        o.cycles = SW_FIT_CYCLES_MEDOID;
        if (sw_fit_run(manifest, &o, &fits[a], &err) != SW_OK) {
            sw_error_print(&err, stderr);
            return;
        }
        sw_model_data data;
        sw_fit_model_data(&fits[a], &data);
        if (sw_model_from_data(&data, NULL, &models[a], &err) != SW_OK) return;
    }
    fixture_ok = 1;
}

static void teardown(void) {
    for (int a = 0; a < METHODS; a++) {
        sw_model_destroy(models[a]);
        sw_fit_free(&fits[a]);
    }
    sw_test_remove_dir(dir);
}

/* The level cycle of a fit's sample, as sw_level_cycle_from_bvh makes it for an engine. */
static void level_cycle(const sw_fit *fit, int sample, sw_level_cycle *out) {
    sw_bvh bvh;
    sw_error err;
    ck_assert_int_eq(sw_bvh_read_file(fit->samples[sample].path, NULL, &bvh, &err), SW_OK);
    ck_assert_int_eq(sw_level_cycle_from_bvh(&bvh, NULL, 1.0, out, &err), SW_OK);
    ck_assert_int_eq(out->first_frame, fit->samples[sample].first_frame);
    sw_bvh_free(&bvh);
}

/* The binding desc of a level cycle, with the field appended after 0.2 (events) in use. */
static sw_walk_desc walk_desc(const sw_level_cycle *c, const sw_gait_events *events) {
    sw_walk_desc wd = sw_level_cycle_walk_desc(c);
    wd.size = (uint32_t)sizeof wd;
    wd.events = events;
    return wd;
}

static sw_walk *bind(const sw_model *model, const sw_level_cycle *c, const sw_gait_events *events, sw_result expect) {
    sw_walk_desc wd = walk_desc(c, events);
    sw_walk *walk = NULL;
    sw_result r = sw_walk_create(model, &wd, &walk);
    ck_assert_msg(r == expect, "bind: %s, expected %s", sw_result_string(r), sw_result_string(expect));
    return walk;
}

/* Binding repeats the fit: every level sample bound by the runtime gets the fit's own time map
 * back. The runtime takes the cycle in float and aligns in double; the landmark and linear maps
 * are smooth in the events, which float moves by ~1e-6 of a frame, so 1e-3 frames holds them;
 * a DTW path is discrete, and float rounding of the pose distances could flip a tie between two
 * paths by one cell: at most one reference frame may differ, by at most 1 sample frame. */
START_TEST(binding_repeats_the_fit) {
    ck_assert(fixture_ok);
    const sw_fit *fit = &fits[_i];
    sw_model_alignment al;
    ck_assert_int_eq(sw_model_get_alignment(models[_i], &al), SW_OK);
    ck_assert_int_eq(al.method, _i);
    ck_assert_int_eq(al.has_gait_events, 1);
    ck_assert_int_eq(al.right_foot, fit->right_foot);
    ck_assert_int_eq(al.left_foot, fit->left_foot);
    ck_assert_double_eq_tol(al.reference_events.right_toe_off, fit->reference_events[SW_GAIT_RIGHT_TOE_OFF], 1e-6);
    int levels = 0;
    for (int l = 0; l < fit->sample_count; l++) {
        if (fit->samples[l].value != 0.0) continue;
        sw_level_cycle c;
        level_cycle(fit, l, &c);
        sw_walk *walk = bind(models[_i], &c, NULL, SW_OK);
        sw_walk_info wi;
        sw_walk_get_info(walk, &wi);
        sw_walk_events we;
        ck_assert_int_eq(sw_walk_get_events(walk, &we), SW_OK);
        const double *want = fit->time_maps + (size_t)l * (size_t)fit->frames;
        int off = 0;
        double worst = 0;
        for (int m = 0; m < fit->frames; m++) {
            double d = fabs(wi.time_map[m] - want[m]);
            worst = fmax(worst, d);
            off += d > 1e-3;
        }
        int discrete = _i == SW_ALIGN_DTW || _i == SW_ALIGN_EVENTS_DTW;
        ck_assert_msg(discrete ? off <= 1 && worst <= 1.0 : worst <= 1e-3, "%s, %s: %d frames off, worst %g",
                      sw_alignment_name((sw_alignment)_i), fit->samples[l].path, off, worst);
        /* the walk's own events are the fit's of this cycle, the reference's the model's */
        ck_assert_int_eq(we.has_events, 1);
        const double *e = fit->events + (size_t)l * SW_GAIT_EVENT_COUNT;
        ck_assert_float_eq(we.events.right_heel_strike, 0.0f);
        ck_assert_double_eq_tol(we.events.left_toe_off, e[SW_GAIT_LEFT_TOE_OFF], 1e-5);
        ck_assert_double_eq_tol(we.events.left_heel_strike, e[SW_GAIT_LEFT_HEEL_STRIKE], 1e-5);
        ck_assert_double_eq_tol(we.events.right_toe_off, e[SW_GAIT_RIGHT_TOE_OFF], 1e-5);
        ck_assert_double_eq_tol(we.reference_events.left_heel_strike, fit->reference_events[SW_GAIT_LEFT_HEEL_STRIKE],
                                1e-6);
        sw_walk_destroy(walk);
        sw_level_cycle_free(&c);
        levels++;
    }
    ck_assert_int_eq(levels, 3);
}
END_TEST

/* The right toe tip's height above its lowest point, by the library's forward kinematics of the
 * generated treadmill walk (level: the belt is the plane y = lowest). */
static double toe_height(const sw_bvh *b, int toe, int f, double lowest) {
    sw_joint_world w[64];
    ck_assert_int_le(b->skeleton.joint_count, 64);
    sw_fk_frame(&b->skeleton, b->values + (size_t)f * (size_t)b->skeleton.channel_count, w);
    return (double)w[toe].end_site[1] - lowest;
}

/* The detected right toe-off (Zeni's: the toe tip furthest behind the root) against the frame
 * where the generator's toe tip has left its belt by 5 mm. On the generator calibrated to real
 * walking the toe leaves the belt before the tip is furthest behind, by 0-11 % of the cycle
 * (measured 0.1, 1.7 and 10.7 % on this set's level walks): the generator lifts the trailing
 * foot as the other lands, while the hip, on the real curves, extends further until about 0.6.
 * The event is a landmark of the limb's kinematics, the same on every walk, not the contact:
 * held to the toe having left by 2 % after it and at most 12 % before. The events are in walking
 * order, the toe-off in 0.55-0.66 of the cycle (real walkers' 0.60 or so) and the left heel
 * strike (the left foot furthest forward) a little before half the cycle: the foot is furthest
 * forward 0.43-0.46 into the cycle, 3-5 % before its ankle comes down on the belt at about 0.49. */
START_TEST(toe_off_where_the_toe_leaves_the_belt) {
    ck_assert(fixture_ok);
    const sw_fit *fit = &fits[SW_ALIGN_EVENTS];
    int toe = sw_skeleton_find_joint(&fit->skeleton, "RightToe");
    ck_assert_int_gt(toe, 0);
    for (int l = 0; l < fit->sample_count; l++) {
        if (fit->samples[l].value != 0.0) continue;
        sw_bvh b;
        sw_error err;
        ck_assert_int_eq(sw_bvh_read_file(fit->samples[l].path, NULL, &b, &err), SW_OK);
        int first = fit->samples[l].first_frame, last = fit->samples[l].last_frame;
        double lowest = INFINITY;
        for (int f = first; f <= last; f++) lowest = fmin(lowest, toe_height(&b, toe, f, 0.0));
        int lift = -1;
        for (int f = first + (last - first) / 3; f <= last && lift < 0; f++)
            if (toe_height(&b, toe, f, lowest) > 0.5) lift = f;
        ck_assert_int_ge(lift, 0);
        double truth = (double)(lift - first) / (last - first);
        const double *e = fit->events + (size_t)l * SW_GAIT_EVENT_COUNT;
        printf("alignment: %s: right toe-off %.3f, toe leaves the belt at %.3f\n", fit->samples[l].path,
               e[SW_GAIT_RIGHT_TOE_OFF], truth);
        ck_assert(truth < e[SW_GAIT_RIGHT_TOE_OFF] + 0.02 && truth > e[SW_GAIT_RIGHT_TOE_OFF] - 0.12);
        ck_assert(e[SW_GAIT_RIGHT_TOE_OFF] > 0.55 && e[SW_GAIT_RIGHT_TOE_OFF] < 0.66);
        ck_assert(e[SW_GAIT_LEFT_TOE_OFF] < e[SW_GAIT_LEFT_HEEL_STRIKE]);
        ck_assert(e[SW_GAIT_LEFT_HEEL_STRIKE] > 0.40 && e[SW_GAIT_LEFT_HEEL_STRIKE] < 0.52);
        sw_bvh_free(&b);
    }
}
END_TEST

/* The engine's own events override the detected ones: the same events give the same map, events
 * moved give a map through them (the landmark map takes reference events to the given ones), and
 * bad events get their codes, on a model of any method. */
START_TEST(engine_events_override) {
    ck_assert(fixture_ok);
    const sw_fit *fit = &fits[SW_ALIGN_EVENTS];
    const sw_model *model = models[SW_ALIGN_EVENTS];
    int l = 0;
    while (fit->samples[l].value != 0.0) l++;
    sw_level_cycle c;
    level_cycle(fit, l, &c);
    sw_walk *detected = bind(model, &c, NULL, SW_OK);
    sw_walk_info di;
    sw_walk_get_info(detected, &di);
    sw_walk_events de, ge;
    sw_walk_get_events(detected, &de);
    sw_gait_events same = de.events;
    sw_walk *given = bind(model, &c, &same, SW_OK);
    sw_walk_info gi;
    sw_walk_get_info(given, &gi);
    /* the detected events reach the engine as floats: the map agrees to their rounding */
    for (int m = 0; m < fit->frames; m++) ck_assert_double_eq_tol(gi.time_map[m], di.time_map[m], 1e-4);
    sw_walk_destroy(given);
    /* the left heel strike 5 % further into the cycle: the reference frame at the reference's
     * left heel strike stands for the given one */
    sw_gait_events moved = same;
    moved.left_heel_strike += 0.05f;
    given = bind(model, &c, &moved, SW_OK);
    sw_walk_get_info(given, &gi);
    sw_walk_get_events(given, &ge);
    ck_assert_float_eq(ge.events.left_heel_strike, moved.left_heel_strike);
    double at = ge.reference_events.left_heel_strike * (fit->frames - 1);
    double frame = sw_time_map_eval(gi.time_map, fit->frames, at) / (c.frame_count - 1);
    ck_assert_double_eq_tol(frame, moved.left_heel_strike, 2e-3); /* tau is linear between its M frames */
    sw_walk_destroy(given);
    /* bad events */
    sw_gait_events bad = same;
    bad.left_heel_strike = bad.right_toe_off + 0.01f; /* out of walking order */
    for (int a = 0; a < METHODS; a++) sw_walk_destroy(bind(models[a], &c, &bad, SW_ERROR_GAIT_EVENTS));
    bad = same;
    bad.left_toe_off = 0.005f; /* closer to the heel strike than 0.02 */
    sw_walk_destroy(bind(model, &c, &bad, SW_ERROR_GAIT_EVENTS));
    bad = same;
    bad.right_heel_strike = 0.1f; /* the cycle starts at the right heel strike */
    sw_walk_destroy(bind(model, &c, &bad, SW_ERROR_INVALID_ARGUMENT));
    bad = same;
    bad.right_toe_off = NAN;
    sw_walk_destroy(bind(model, &c, &bad, SW_ERROR_NON_FINITE));
    /* through sw_character_create as well */
    sw_walk_desc wd = walk_desc(&c, &bad);
    sw_character_desc cd = {0};
    cd.bind = &wd;
    sw_character *ch = NULL;
    ck_assert_int_eq(sw_character_create(model, &cd, &ch), SW_ERROR_NON_FINITE);
    ck_assert_ptr_null(ch);
    /* a desc of 0.2's layout (size 0: no events field) binds with the detected events */
    wd = walk_desc(&c, NULL);
    wd.size = 0;
    sw_walk *old = NULL;
    ck_assert_int_eq(sw_walk_create(model, &wd, &old), SW_OK);
    sw_walk_events oe;
    sw_walk_get_events(old, &oe);
    ck_assert_float_eq(oe.events.left_heel_strike, de.events.left_heel_strike);
    sw_walk_destroy(old);
    ck_assert_int_eq(sw_walk_get_events(NULL, &oe), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(oe.has_events, 0);
    sw_walk_destroy(detected);
    sw_level_cycle_free(&c);
}
END_TEST

/* A cycle whose feet never move (a standing pose repeated) has no gait events: a model that
 * aligns on events refuses it with SW_ERROR_GAIT_EVENTS, a DTW or linear model binds it
 * without events. */
START_TEST(a_cycle_without_events) {
    ck_assert(fixture_ok);
    const sw_fit *fit = &fits[SW_ALIGN_EVENTS];
    int l = 0;
    while (fit->samples[l].value != 0.0) l++;
    sw_level_cycle c;
    level_cycle(fit, l, &c);
    const int C = fit->channels;
    for (int f = 1; f < c.frame_count; f++) memcpy(c.values + (size_t)f * (size_t)C, c.values, (size_t)C * sizeof(float));
    sw_walk_destroy(bind(models[SW_ALIGN_EVENTS], &c, NULL, SW_ERROR_GAIT_EVENTS));
    sw_walk_destroy(bind(models[SW_ALIGN_EVENTS_DTW], &c, NULL, SW_ERROR_GAIT_EVENTS));
    for (int a = 0; a < METHODS; a++) {
        if (a == SW_ALIGN_EVENTS || a == SW_ALIGN_EVENTS_DTW) continue;
        sw_walk *walk = bind(models[a], &c, NULL, SW_OK);
        sw_walk_events we;
        sw_walk_get_events(walk, &we);
        ck_assert_int_eq(we.has_events, 0);
        sw_walk_destroy(walk);
    }
    sw_level_cycle_free(&c);
}
END_TEST

/* The landmark map itself: pinned, strictly increasing, through the events, and the identity
 * when both event sets agree; smoothing keeps it monotone and pinned. */
START_TEST(landmark_map_properties) {
    const double ref[3] = {0.1, 0.48, 0.61}, sample[3] = {0.14, 0.5, 0.66};
    enum { M = 40, N = 131 };
    double tau[M], scratch[M];
    sw__event_time_map(ref, ref, M, N, tau);
    for (int m = 0; m < M; m++) ck_assert_double_eq_tol(tau[m], m * (N - 1.0) / (M - 1.0), 1e-9);
    sw__event_time_map(ref, sample, M, N, tau);
    ck_assert_double_eq(tau[0], 0.0);
    ck_assert_double_eq(tau[M - 1], N - 1.0);
    for (int m = 1; m < M; m++) ck_assert(tau[m] > tau[m - 1]);
    for (int k = 0; k < 3; k++)
        ck_assert_double_eq_tol(sw_time_map_eval(tau, M, ref[k] * (M - 1)) / (N - 1), sample[k], 2e-3);
    sw__time_map_smooth(tau, M, 8, 1e-6, scratch);
    ck_assert_double_eq(tau[0], 0.0);
    ck_assert_double_eq(tau[M - 1], N - 1.0);
    for (int m = 1; m < M; m++) ck_assert(tau[m] > tau[m - 1]);
}
END_TEST

Suite *sw_alignment_suite(void) {
    Suite *s = suite_create("alignment");
    TCase *tc = tcase_create("alignment");
    tcase_add_unchecked_fixture(tc, setup, teardown);
    tcase_set_timeout(tc, 300);
    tcase_add_loop_test(tc, binding_repeats_the_fit, 0, METHODS);
    tcase_add_test(tc, toe_off_where_the_toe_leaves_the_belt);
    tcase_add_test(tc, engine_events_override);
    tcase_add_test(tc, a_cycle_without_events);
    tcase_add_test(tc, landmark_map_properties);
    suite_add_tcase(s, tc);
    return s;
}
