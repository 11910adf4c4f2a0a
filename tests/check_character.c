/* The runtime's walks and characters (src/walk.c, src/character.c) against models fitted in
 * process from small generated sets: the level walk comes back exactly, the per-frame pose
 * agrees with an independent double-precision computation of docs/method.md#4-the-difference-vector
 * and #5-timing, the timing follows the cycle line, the slope policy of slopewalk.h holds, no frame allocates, threads
 * and the batch job give the same bits as single calls. */
#include <dirent.h>
#include <float.h>
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "test_util.h"

Suite *sw_character_suite(void);

/* ---------------------------------------------------------------------------------------
 * The fixture: built once per process (an unchecked fixture runs in the parent before Check
 * forks each test), read-only afterwards.
 * ------------------------------------------------------------------------------------- */

enum { PEOPLE = 3, EXTRA = 1 };

static const double up_slopes[] = {0.0, 10.0, 20.0};
static const double two_slopes[] = {-10.0, 0.0, 10.0, 20.0};

typedef struct cycle_data {
    int frames;       /* N */
    double rate;      /* frames per second */
    float *values;    /* N x C */
} cycle_data;

static struct fixture {
    int ready;
    sw_gen_desc gen;          /* the uphill set's desc (its people also make the cycles) */
    sw_model *up, *two;       /* slopes 0..20 (one side) and -10..20 (two sides) */
    sw_model_info up_info, two_info;
    int C, J;
    cycle_data own;           /* person 0's level cycle (in the set) */
    cycle_data extra_level;   /* the extra person's level cycle (not in the set) */
    cycle_data extra_true20;  /* the same extra person's generated 20-degree cycle */
    sw_walk *up_walk, *two_walk; /* person 0's cycle bound to each model */
    int leg[256];             /* the leg rotation channels (DTW weight > 0 in the fit) */
    int leg_count;
    sw_layout layout;         /* the generator's skeleton, as the runtime checks it */
    void *layout_memory;
} fx;


static void die(const char *what, sw_result r, const sw_error *err) {
    fprintf(stderr, "check_character fixture: %s failed: %s (%s)\n", what, sw_result_string(r),
            err ? err->message : "");
    exit(EXIT_FAILURE);
}

/* Generates the set, fits it, writes the model to memory and loads it back. */
static sw_model *build_model(const double *slopes, int count) {
    sw_gen_desc d = fx.gen;
    d.slope_count = count;
    d.slopes_deg = slopes;
    sw_fit fit;
    sw_model *model = NULL;
    sw_test_fit_model(&d, &fit, &model);
    if (fx.leg_count == 0)
        for (int c = 0; c < fit.channels && fx.leg_count < 256; c++)
            if (fit.weights[c] > 0.0) fx.leg[fx.leg_count++] = c;
    sw_fit_free(&fit);
    return model;
}

/* A generated walk's prepared level cycle (what an engine would hand to the runtime). */
static void make_cycle(int person, double slope, cycle_data *out) {
    sw_level_cycle cycle;
    sw_test_level_cycle(&fx.gen, person, slope, &cycle);
    size_t n = (size_t)cycle.frame_count * (size_t)cycle.channel_count;
    out->frames = cycle.frame_count;
    out->rate = cycle.frame_rate;
    out->values = malloc(n * sizeof *out->values);
    if (!out->values) die("malloc", SW_ERROR_OUT_OF_MEMORY, NULL);
    memcpy(out->values, cycle.values, n * sizeof *out->values);
    sw_level_cycle_free(&cycle);
}

/* The binding desc of a cycle: its values, the model's channel count and the layout. */
static sw_walk_desc bind_desc(const cycle_data *cycle) {
    sw_walk_desc wd = {0};
    wd.cycle = cycle->values;
    wd.channel_count = (size_t)fx.C;
    wd.frame_count = cycle->frames;
    wd.frame_rate = (float)cycle->rate;
    wd.layout = &fx.layout;
    return wd;
}

static sw_walk *make_walk(const sw_model *model, const cycle_data *cycle) {
    sw_walk_desc wd = bind_desc(cycle);
    wd.ground_speed = 120.0f;
    sw_walk *walk = NULL;
    sw_result r = sw_walk_create(model, &wd, &walk);
    if (r != SW_OK) die("sw_walk_create", r, NULL);
    return walk;
}

static void fixture_setup(void) {
    if (fx.ready) return;
    fx.gen = (sw_gen_desc){0};
    fx.gen.seed = 2013;
    fx.gen.people = PEOPLE;
    fx.gen.duration_s = 6.0;
    fx.gen.extra_people = EXTRA;
    fx.up = build_model(up_slopes, 3);
    fx.two = build_model(two_slopes, 4);
    sw_model_get_info(fx.up, &fx.up_info);
    sw_model_get_info(fx.two, &fx.two_info);
    fx.C = fx.up_info.channel_count;
    fx.J = fx.up_info.joint_count;
    sw_skeleton skeleton;
    if (sw_gen_standard_skeleton(&skeleton) != SW_OK ||
        sw_skeleton_layout(&skeleton, &fx.layout, &fx.layout_memory) != SW_OK)
        die("the standard skeleton's layout", SW_ERROR_OUT_OF_MEMORY, NULL);
    sw_skeleton_free(&skeleton);
    make_cycle(0, 0.0, &fx.own);
    make_cycle(PEOPLE, 0.0, &fx.extra_level);
    make_cycle(PEOPLE, 20.0, &fx.extra_true20);
    fx.up_walk = make_walk(fx.up, &fx.own);
    fx.two_walk = make_walk(fx.two, &fx.own);
    fx.ready = 1;
}

static void fixture_teardown(void) {
    /* Kept for the whole process: every test case reuses it. */
}

/* ---------------------------------------------------------------------------------------
 * Helpers
 * ------------------------------------------------------------------------------------- */

static sw_character *make_character(const sw_model *model, const sw_walk *walk, float start_phase,
                                    float start_slope) {
    sw_character_desc cd = {0};
    cd.walk = walk;
    cd.start_phase = start_phase;
    cd.start_slope = start_slope;
    sw_character *ch = NULL;
    ck_assert_int_eq(sw_character_create(model, &cd, &ch), SW_OK);
    ck_assert_ptr_nonnull(ch);
    return ch;
}

static double max_abs_diff(const float *a, const float *b, int n) {
    double m = 0.0;
    for (int i = 0; i < n; i++) {
        double d = fabs((double)a[i] - (double)b[i]);
        if (d > m) m = d;
    }
    return m;
}

/* The model's side for a slope's sign (side 1 below 0), or 0 when absent. */
static int get_side(const sw_model *model, double slope, sw_model_side *out) {
    return sw_model_get_side(model, slope < 0.0 ? 1 : 0, out) == SW_OK;
}

/* T(slope) = T_own * T_line(slope) / T_line(0) (docs/method.md#5-timing), straight from the side's line. */
static double expected_period(const sw_model *model, const sw_walk *walk, double slope) {
    sw_walk_info wi;
    sw_walk_get_info(walk, &wi);
    sw_model_side side;
    if (slope == 0.0 || !get_side(model, slope, &side)) return wi.duration;
    return wi.duration * (side.cycle_intercept + side.cycle_slope * slope) / side.cycle_intercept;
}

/* The closing window of a cycle of F frames (docs/runtime.md, "Seamless loops"). */
static int closing_window(int F) { return (F - 1 + 5) / 10 > 2 ? (F - 1 + 5) / 10 : 2; }

/* Row r (-1..F) of a closed cycle of F rows, periodic across the seam: row -1 is row F-2 less
 * the cycle's wrap (row F-1 - row 0), row F is row 1 plus it. */
static double periodic_row(const float *x, int F, int C, int r, int c) {
    double wrap = (double)x[(size_t)(F - 1) * C + c] - (double)x[c];
    if (r < 0) return x[(size_t)(F - 2) * C + c] - wrap;
    if (r > F - 1) return x[(size_t)C + c] + wrap;
    return x[(size_t)r * C + c];
}

/* The inverse time map at own frame time t as docs/runtime.md states it, in double: w(n) =
 * tau^-1(n) at every own frame (sw_time_map_invert), four passes of [1 2 1] / 4 with the ends
 * pinned, then the cubic Hermite whose slopes are the harmonic means of the neighbouring
 * secants (periodic at the seam). */
static double reference_time_at(const sw_walk *walk, int M, int N, double t) {
    sw_walk_info wi;
    sw_walk_get_info(walk, &wi);
    double *w = malloc((size_t)N * sizeof *w);
    for (int n = 0; n < N; n++) w[n] = sw_time_map_invert(wi.time_map, M, (double)n);
    w[0] = 0.0;
    w[N - 1] = M - 1;
    for (int pass = 0; pass < 4; pass++) {
        double previous = w[0];
        for (int n = 1; n < N - 1; n++) {
            double here = w[n];
            w[n] = 0.25 * (previous + 2.0 * here + w[n + 1]);
            previous = here;
        }
    }
    int i = (int)floor(t);
    if (i > N - 2) i = N - 2;
    double slope[2];
    for (int k = 0; k < 2; k++) {
        int n = i + k;
        double before = n > 0 ? w[n] - w[n - 1] : w[N - 1] - w[N - 2];
        double after = n < N - 1 ? w[n + 1] - w[n] : w[1] - w[0];
        slope[k] = 2.0 * before * after / (before + after);
    }
    double f = t - i, h00 = 2 * f * f * f - 3 * f * f + 1, h10 = f * f * f - 2 * f * f + f, h01 = 3 * f * f - 2 * f * f * f,
           h11 = f * f * f - f * f;
    double r = h00 * w[i] + h10 * slope[0] + h01 * w[i + 1] + h11 * slope[1];
    free(w);
    return r < 0.0 ? 0.0 : r > M - 1 ? M - 1 : r;
}

/* The independent computation of docs/method.md#4-the-difference-vector and #5-timing in double
 * from the public data, evaluated as docs/runtime.md says: the walk's cycle (closed at its seam) as a Catmull-Rom spline at
 * t = p (N - 1), plus slope x the model's difference vector (as the fit made it) as a
 * Catmull-Rom spline at the reference time w(t) (reference_time_at), both periodic across the
 * seam. No clamping of the slope, no limits. */
static void reference_pose(const sw_model *model, const sw_walk *walk, double phase, double slope, double *out) {
    sw_model_info info;
    sw_model_get_info(model, &info);
    sw_walk_info wi;
    sw_walk_get_info(walk, &wi);
    const int C = info.channel_count, M = info.frame_count, N = wi.frame_count;
    const float *own = sw_walk_cycle(walk);
    double t = phase * (N - 1);
    int i = (int)floor(t);
    if (i > N - 2) i = N - 2;
    double f = t - i, cr[4] = {0.5 * (-f * f * f + 2 * f * f - f), 0.5 * (3 * f * f * f - 5 * f * f + 2),
                                0.5 * (-3 * f * f * f + 4 * f * f + f), 0.5 * (f * f * f - f * f)};
    for (int c = 0; c < C; c++) {
        out[c] = 0.0;
        for (int k = 0; k < 4; k++) out[c] += cr[k] * periodic_row(own, N, C, i - 1 + k, c);
    }
    if (slope == 0.0) return;
    /* the pose stood on its ground through the origin: the root lifted by -ground(slope), the
     * curve held beyond 1.5 x the fitted range (docs/runtime.md, "The ground under the pose") */
    sw_model_gait gait;
    if (sw_model_get_gait(model, slope < 0.0 ? 1 : 0, &gait) == SW_OK) {
        double v = slope, far = 1.5 * (slope < 0.0 ? info.parameter_min : info.parameter_max);
        if (slope < 0.0 ? v < far : v > far) v = far;
        out[1] -= gait.ground_linear * v + gait.ground_square * v * v; /* channel 1: the root's Y */
    }
    const float *D = sw_model_direction(model, slope < 0.0 ? 1 : 0);
    if (!D) return;
    double r = reference_time_at(walk, M, N, t);
    int m = (int)floor(r);
    if (m > M - 2) m = M - 2;
    double g = r - m, cd[4] = {0.5 * (-g * g * g + 2 * g * g - g), 0.5 * (3 * g * g * g - 5 * g * g + 2),
                               0.5 * (-3 * g * g * g + 4 * g * g + g), 0.5 * (g * g * g - g * g)};
    for (int c = 0; c < C; c++)
        for (int k = 0; k < 4; k++) out[c] += slope * cd[k] * periodic_row(D, M, C, m - 1 + k, c);
}

/* ---------------------------------------------------------------------------------------
 * 1. Level walking gives the character's own walk back
 * ------------------------------------------------------------------------------------- */

START_TEST(test_level_is_own_walk) {
    const int C = fx.C, N = fx.own.frames;
    float dt = (float)(1.0 / fx.own.rate);
    float *pose = malloc((size_t)C * sizeof *pose);
    const sw_walk *walks[2] = {fx.up_walk, fx.two_walk};
    const sw_model *models[2] = {fx.up, fx.two};
    for (int w = 0; w < 2; w++) {
        sw_character *ch = make_character(models[w], walks[w], 0.0f, 0.0f);
        double worst = 0.0, worst_phase = 0.0;
        for (int k = 0; k <= N - 1; k++) {
            sw_character_state st;
            sw_character_get_state(ch, &st);
            /* The phase advances by dt / T_own = 1/(N-1) per frame; float state (6e-8) and the
             * float dt (relative 3e-8, summed over N frames) stay far below 1e-6. */
            double want = (double)k / (N - 1);
            if (k == N - 1) want = st.phase > 0.5f ? 1.0 : 0.0; /* wrapped to the start */
            double dp = fabs(st.phase - want);
            if (dp > worst_phase) worst_phase = dp;
            if (k <= N - 2) {
                /* Pose k is frame k: the interpolation weight is 0 (or 1 at the next frame)
                 * up to the phase error, 1e-6 x (N-1) frames x at most a few degrees per frame,
                 * plus float rounding of values under 360: far below 1e-4. */
                sw_character_pose(ch, pose, (size_t)fx.C);
                double d = max_abs_diff(pose, sw_walk_cycle(walks[w]) + (size_t)k * C, C);
                if (d > worst) worst = d;
            }
            sw_character_update(ch, dt, 0.0f);
        }
        ck_assert_msg(worst < 1e-4, "model %d: level pose differs from its own frame by %g", w, worst);
        ck_assert_msg(worst_phase < 1e-6, "model %d: phase off by %g", w, worst_phase);
        sw_character_destroy(ch);
    }
    free(pose);
}
END_TEST

/* 1 for the rotation channels of the model's skeleton (angle[c]). */
static void rotation_channels(const sw_model *model, unsigned char *angle) {
    sw_model_info info;
    sw_model_get_info(model, &info);
    for (int j = 0; j < info.joint_count; j++) {
        sw_model_joint joint;
        ck_assert_int_eq(sw_model_get_joint(model, j, &joint), SW_OK);
        for (int k = 0; k < joint.channel_count; k++) angle[joint.first_channel + k] = joint.channels[k] >= 3;
    }
}

/* What closing at the seam promises (docs/runtime.md, "Seamless loops"), for a closed cycle
 * `closed` of the raw cycle `raw` (F rows of C): rows outside the two windows are the raw
 * rows exactly; the ends meet (whole turns on rotation channels); the second difference across
 * the seam is the mean of its neighbours'; nothing moves by more than the correction's bound.
 * Returns the largest end-to-end difference the raw cycle had, so a caller can see the check
 * was not vacuous. */
static double expect_closed(const float *raw, const float *closed, int F, int C, const unsigned char *angle) {
    const int W = closing_window(F);
    /* h1(u) = u (1 - u)^2 peaks at 4/27; the correction's slope term is 0.5 excess / (W h1(1/W))
     * times W h1(u), so it moves a row by at most 0.5 |excess| (4/27) / h1(1/W). */
    const double h1_first = (1.0 / W) * (1.0 - 1.0 / W) * (1.0 - 1.0 / W);
    double largest_gap = 0.0;
    for (int c = 0; c < C; c++) {
        for (int f = W + 1; f <= F - 2 - W; f++)
            ck_assert_msg(closed[(size_t)f * C + c] == raw[(size_t)f * C + c], "row %d channel %d moved", f, c);
        const float *x = raw + c, *y = closed + c;
        double gap = (double)x[(size_t)(F - 1) * C] - x[0], wrap = angle[c] ? 360.0 * round(gap / 360.0) : 0.0;
        largest_gap = fmax(largest_gap, fabs(gap - wrap));
        double joined = (double)y[(size_t)(F - 1) * C] - y[0] - wrap;
        /* float rows of values under a few hundred: 1e-4 */
        ck_assert_msg(fabs(joined) < 1e-4, "channel %d: the ends differ by %g after closing", c, joined);
        double second[3];
        second[0] = (double)y[2 * (size_t)C] - 2.0 * y[C] + y[0];
        second[1] = ((double)y[C] - y[0]) - ((double)y[(size_t)(F - 1) * C] - y[(size_t)(F - 2) * C]);
        second[2] = (double)y[(size_t)(F - 1) * C] - 2.0 * y[(size_t)(F - 2) * C] + y[(size_t)(F - 3) * C];
        ck_assert_msg(fabs(second[1] - 0.5 * (second[0] + second[2])) < 2e-4,
                      "channel %d: the seam's second difference %g, its neighbours' %g and %g", c, second[1], second[0],
                      second[2]);
        double excess = ((double)x[C] - x[0]) - ((double)x[(size_t)(F - 1) * C] - x[(size_t)(F - 2) * C]) -
                        0.5 * (((double)x[2 * (size_t)C] - 2.0 * x[C] + x[0]) +
                               ((double)x[(size_t)(F - 1) * C] - 2.0 * x[(size_t)(F - 2) * C] + x[(size_t)(F - 3) * C]));
        double bound = 0.5 * fabs(gap - wrap) + 0.5 * fabs(excess) * (4.0 / 27.0) / h1_first + 1e-4;
        for (int f = 0; f < F; f++)
            ck_assert_msg(fabs((double)y[(size_t)f * C] - x[(size_t)f * C]) <= bound, "row %d channel %d moved by %g > %g",
                          f, c, fabs((double)y[(size_t)f * C] - x[(size_t)f * C]), bound);
    }
    return largest_gap;
}

START_TEST(test_cycle_closed_at_seam) {
    const int C = fx.C, N = fx.own.frames, M = fx.up_info.frame_count;
    unsigned char angle[256];
    rotation_channels(fx.up, angle);
    const float *closed = sw_walk_cycle(fx.up_walk);
    ck_assert_ptr_nonnull(closed);
    ck_assert_ptr_null(sw_walk_cycle(NULL));
    double gap = expect_closed(fx.own.values, closed, N, C, angle);
    fprintf(stderr, "character seam: the captured cycle's ends differ by up to %.3f (degrees or cm)\n", gap);
    ck_assert_msg(gap > 0.05, "the fixture's cycle closes already (%g): the test would prove nothing", gap);
    /* A closed cycle binds to itself: the correction is 0 when there is nothing to close (to
     * the float rounding of the one pass, 1e-4). */
    cycle_data again = {N, fx.own.rate, malloc((size_t)N * C * sizeof(float))};
    memcpy(again.values, closed, (size_t)N * C * sizeof(float));
    sw_walk *w2 = make_walk(fx.up, &again);
    ck_assert_msg(max_abs_diff(sw_walk_cycle(w2), closed, N * C) < 1e-4, "closing a closed cycle moved it");
    sw_walk_destroy(w2);
    free(again.values);
    /* The difference vector: the sum of the side's lines and components, not closed (its ends
     * are the reference's right heel strike both; docs/runtime.md, "Seamless loops"). */
    sw_model_side side;
    ck_assert_int_eq(sw_model_get_side(fx.up, 0, &side), SW_OK);
    float *sum = malloc((size_t)M * C * sizeof *sum);
    for (size_t i = 0; i < (size_t)M * C; i++) {
        double d = 0.0;
        for (int k = 0; k < side.component_count; k++) d += side.slope[k] * side.components[(size_t)k * M * C + i];
        sum[i] = (float)d;
    }
    /* The load sums in double in the same order and rounds once, as here: the same floats. */
    ck_assert_msg(max_abs_diff(sum, sw_model_direction(fx.up, 0), M * C) == 0.0, "the difference vector moved at load");
    free(sum);
}
END_TEST

/* Closing a cycle whose values lie near the cap (+-SW_WALK_MAX_VALUE) keeps it finite: the
 * closing's slope term must not come from differences of such values, which cancel to 0 (a
 * fuzzed cycle gave NaN so, tests/data/fuzz/bind). */
START_TEST(test_cycle_near_the_cap_closes_finite) {
    const int C = fx.C, N = fx.own.frames;
    cycle_data big = {N, fx.own.rate, malloc((size_t)N * C * sizeof(float))};
    memcpy(big.values, fx.own.values, (size_t)N * C * sizeof(float));
    for (int f = 0; f < N; f++) big.values[(size_t)f * C + 7] = SW_WALK_MAX_VALUE * (1.0f - 1e-3f * (float)f / (float)N);
    sw_walk *walk = make_walk(fx.up, &big);
    const float *closed = sw_walk_cycle(walk);
    for (size_t i = 0; i < (size_t)N * C; i++) ck_assert_msg(isfinite(closed[i]), "value %zu of the closed cycle", i);
    sw_character *ch = make_character(fx.up, walk, 0.0f, 10.0f);
    float *pose = malloc((size_t)C * sizeof *pose);
    for (int f = 0; f < 2 * N; f++) {
        sw_character_update(ch, (float)(1.0 / fx.own.rate), 10.0f);
        ck_assert_int_eq(sw_character_pose(ch, pose, (size_t)C), SW_OK);
        for (int c = 0; c < C; c++) ck_assert_msg(isfinite(pose[c]), "frame %d channel %d", f, c);
    }
    free(pose);
    sw_character_destroy(ch);
    sw_walk_destroy(walk);
    free(big.values);
}
END_TEST

/* The loop has no hitch at any slope: played at its own frame rate for three cycles, the
 * largest second difference of any leg channel at a seam (the frames on both sides of each
 * wrap) is no larger than the largest anywhere else (issue 9, goal 1). Uphill 0 to 30 (30
 * extrapolated) and downhill to -10 on the two-sided model. */
static double seam_ratio(const sw_model *model, const sw_walk *walk, float slope) {
    const int C = fx.C;
    sw_character_desc cd = {0};
    cd.walk = walk;
    cd.start_slope = slope;
    cd.extrapolation = 2.0f;
    sw_character *ch = NULL;
    ck_assert_int_eq(sw_character_create(model, &cd, &ch), SW_OK);
    sw_character_state st;
    sw_character_get_state(ch, &st);
    const float dt = (float)(1.0 / fx.own.rate);
    int frames = (int)ceil(3.0 * st.cycle_duration / dt);
    float *x = malloc((size_t)frames * C * sizeof *x), previous = 0.0f;
    char *wrap = calloc((size_t)frames, 1);
    for (int f = 0; f < frames; f++) {
        if (f) sw_character_update(ch, dt, slope);
        sw_character_get_state(ch, &st);
        wrap[f] = f > 0 && st.phase < previous;
        previous = st.phase;
        sw_character_pose(ch, x + (size_t)f * C, (size_t)C);
    }
    double at_seam = 0.0, elsewhere = 0.0;
    for (int f = 1; f + 1 < frames; f++) {
        int near = wrap[f] || wrap[f + 1] || (f > 1 && wrap[f - 1]);
        for (int q = 0; q < fx.leg_count; q++) {
            int c = fx.leg[q];
            double d2 = fabs((double)x[(size_t)(f + 1) * C + c] - 2.0 * x[(size_t)f * C + c] + x[(size_t)(f - 1) * C + c]);
            if (near) at_seam = fmax(at_seam, d2);
            else elsewhere = fmax(elsewhere, d2);
        }
    }
    free(x);
    free(wrap);
    sw_character_destroy(ch);
    return at_seam / elsewhere;
}

START_TEST(test_seamless_at_every_slope) {
    const float up[] = {0.0f, 10.0f, 20.0f, 30.0f}, down[] = {-5.0f, -10.0f};
    double worst = 0.0;
    for (int k = 0; k < 4; k++) {
        double r = seam_ratio(fx.up, fx.up_walk, up[k]);
        fprintf(stderr, "character seam kink at %4.0f deg: %.2f x the largest elsewhere\n", (double)up[k], r);
        worst = fmax(worst, r);
    }
    for (int k = 0; k < 2; k++) worst = fmax(worst, seam_ratio(fx.two, fx.two_walk, down[k]));
    ck_assert_msg(worst <= 1.0, "a seam kinks %.2f x the largest kink elsewhere", worst);
}
END_TEST

/* ---------------------------------------------------------------------------------------
 * 2. The runtime agrees with an independent computation of the method
 * ------------------------------------------------------------------------------------- */

/* Largest difference over all channels between the runtime and reference_pose at: 1000
 * phases set through start_phase, every own frame exactly, and 600 frames of a running
 * character with irregular dt (its phase read back from the state). */
static double agreement(const sw_model *model, const sw_walk *walk, float slope) {
    const int C = fx.C, N = fx.own.frames;
    float *pose = malloc((size_t)C * sizeof *pose);
    double *want = malloc((size_t)C * sizeof *want);
    double worst = 0.0;
    for (int j = 0; j < 1000 + N - 1; j++) {
        float p = j < 1000 ? (float)((j + 0.37) / 1000.0) : (float)((double)(j - 1000) / (N - 1));
        sw_character *ch = make_character(model, walk, p, slope);
        sw_character_pose(ch, pose, (size_t)fx.C);
        reference_pose(model, walk, (double)p, slope, want);
        for (int c = 0; c < C; c++) worst = fmax(worst, fabs(pose[c] - want[c]));
        sw_character_destroy(ch);
    }
    sw_character *ch = make_character(model, walk, 0.0f, slope);
    for (int j = 0; j < 600; j++) {
        double u = fmod(j * 0.6180339887, 1.0);
        sw_character_update(ch, (float)(0.004 + 0.013 * u), slope);
        sw_character_state st;
        sw_character_get_state(ch, &st);
        ck_assert_float_eq(st.slope, slope);
        sw_character_pose(ch, pose, (size_t)fx.C);
        /* The state's float phase is within 6e-8 of the runtime's double one: 1e-5 frames,
         * 1e-4 degrees at the steepest channel's few degrees per frame at most. */
        reference_pose(model, walk, (double)st.phase, slope, want);
        for (int c = 0; c < C; c++) worst = fmax(worst, fabs(pose[c] - want[c]));
    }
    sw_character_destroy(ch);
    free(pose);
    free(want);
    return worst;
}

START_TEST(test_agrees_with_method) {
    /* 1e-3 degrees: the runtime works in float on values under a few hundred degrees (rounding
     * ~3e-5 per operation) with D rounded to float (relative 6e-8, times slope 20); any mistake
     * in the method (a frame off, the warp used forwards instead of inverted, a component or
     * side missed) moves the pose by tenths of a degree to degrees. */
    double up = agreement(fx.up, fx.up_walk, 20.0f);
    double up_two = agreement(fx.two, fx.two_walk, 20.0f);
    double down = agreement(fx.two, fx.two_walk, -10.0f);
    fprintf(stderr, "character agreement: max |runtime - double| = %.3g (20 deg), %.3g (20 deg, two sides), %.3g (-10 deg)\n",
            up, up_two, down);
    ck_assert_msg(up < 1e-3, "slope 20: %g", up);
    ck_assert_msg(up_two < 1e-3, "slope 20, two-sided model: %g", up_two);
    ck_assert_msg(down < 1e-3, "slope -10: %g", down);
    /* The comparison is not vacuous: the slope term itself is degrees large. */
    const int C = fx.C;
    double *level = malloc((size_t)C * sizeof *level), *slope20 = malloc((size_t)C * sizeof *slope20);
    double biggest = 0.0;
    for (int j = 0; j < 100; j++) {
        reference_pose(fx.up, fx.up_walk, j / 100.0, 0.0, level);
        reference_pose(fx.up, fx.up_walk, j / 100.0, 20.0, slope20);
        for (int c = 0; c < C; c++) biggest = fmax(biggest, fabs(slope20[c] - level[c]));
    }
    ck_assert_msg(biggest > 1.0, "the 20-degree change is only %g degrees", biggest);
    free(level);
    free(slope20);
}
END_TEST

/* Binding puts a cycle on the reference's branch by the fit's rule (shared/angle.h): the same
 * level cycle with whole turns added to its rotation channels (+360 on some, -720 on others)
 * binds to the bit-identical time map and cost. The cycle is first rounded to 1/256 degree, so
 * that the values with the turns added are exact floats too and the comparison can be exact:
 * without the branch step the turns would add (360 x 360) per weighted channel to every pose
 * distance and bend the path. */
START_TEST(test_whole_turns_bind_alike) {
    const int C = fx.C, N = fx.own.frames;
    size_t n = (size_t)N * (size_t)C;
    float *plain = malloc(n * sizeof *plain), *turned = malloc(n * sizeof *turned);
    ck_assert_ptr_nonnull(plain);
    ck_assert_ptr_nonnull(turned);
    for (size_t i = 0; i < n; i++) plain[i] = turned[i] = roundf(fx.own.values[i] * 256.0f) / 256.0f;
    int changed = 0;
    for (int j = 0; j < fx.J; j++) {
        sw_model_joint joint;
        ck_assert_int_eq(sw_model_get_joint(fx.up, j, &joint), SW_OK);
        for (int k = 0; k < joint.channel_count; k++) {
            if (joint.channels[k] < 3) continue; /* positions */
            int c = joint.first_channel + k;
            float turns = (c % 3 == 0) ? 360.0f : (c % 3 == 1) ? -720.0f : 0.0f;
            for (int f = 0; f < N; f++) turned[(size_t)f * C + c] += turns;
            changed += turns != 0.0f;
        }
    }
    ck_assert_int_gt(changed, 10);
    cycle_data a = {N, fx.own.rate, plain}, b = {N, fx.own.rate, turned};
    sw_walk *wa = make_walk(fx.up, &a), *wb = make_walk(fx.up, &b);
    sw_walk_info ia, ib;
    sw_walk_get_info(wa, &ia);
    sw_walk_get_info(wb, &ib);
    ck_assert_int_eq(ia.frame_count, ib.frame_count);
    ck_assert(memcmp(ia.time_map, ib.time_map, (size_t)fx.up_info.frame_count * sizeof *ia.time_map) == 0);
    ck_assert(memcmp(&ia.dtw_cost, &ib.dtw_cost, sizeof ia.dtw_cost) == 0);
    sw_walk_destroy(wa);
    sw_walk_destroy(wb);
    free(plain);
    free(turned);
}
END_TEST

/* ---------------------------------------------------------------------------------------
 * 3. Cycle duration and phase continuity
 * ------------------------------------------------------------------------------------- */

/* Runs a character at a constant slope with dt for 5.5 expected cycles; returns the largest
 * error of a measured period (steps between consecutive phase wraps, times dt) and writes the
 * mean period over the 4 whole cycles into *mean. */
static double measure_period(const sw_model *model, const sw_walk *walk, float slope, float dt, double *mean) {
    sw_character *ch = make_character(model, walk, 0.0f, slope);
    double T = expected_period(model, walk, slope);
    long steps = (long)ceil(5.5 * T / dt), wraps[8];
    int count = 0;
    float previous = 0.0f;
    for (long i = 1; i <= steps && count < 8; i++) {
        sw_character_update(ch, dt, slope);
        sw_character_state st;
        sw_character_get_state(ch, &st);
        if (st.phase < previous) wraps[count++] = i;
        previous = st.phase;
    }
    sw_character_destroy(ch);
    ck_assert_int_ge(count, 5);
    double worst = 0.0;
    for (int k = 0; k + 1 < count; k++)
        worst = fmax(worst, fabs((double)(wraps[k + 1] - wraps[k]) * (double)dt - T));
    *mean = (double)(wraps[4] - wraps[0]) * (double)dt / 4.0;
    return worst;
}

START_TEST(test_cycle_duration) {
    sw_model_side side;
    ck_assert_int_eq(sw_model_get_side(fx.up, 0, &side), SW_OK);
    ck_assert_msg(side.cycle_slope > 0.0, "the generated walks take longer uphill (line %g + %g s/deg)",
                  side.cycle_intercept, side.cycle_slope);
    const float dt = 1e-3f;
    const struct {
        const sw_model *model;
        const sw_walk *walk;
        float slope;
    } runs[] = {{fx.up, fx.up_walk, 0.0f},    {fx.up, fx.up_walk, 10.0f},  {fx.up, fx.up_walk, 20.0f},
                {fx.up, fx.up_walk, 27.0f},   {fx.two, fx.two_walk, 20.0f}, {fx.two, fx.two_walk, -10.0f},
                {fx.two, fx.two_walk, -14.0f}};
    double previous_duration = 0.0;
    for (size_t r = 0; r < sizeof runs / sizeof runs[0]; r++) {
        double T = expected_period(runs[r].model, runs[r].walk, runs[r].slope), mean = 0.0;
        sw_character *ch = make_character(runs[r].model, runs[r].walk, 0.0f, runs[r].slope);
        sw_character_state st;
        sw_character_get_state(ch, &st);
        sw_character_destroy(ch);
        /* The state's duration is T in float. */
        ck_assert_msg(fabs(st.cycle_duration - T) <= 1e-6 * T, "run %zu: state says %.9g s, the line %.9g s", r,
                      (double)st.cycle_duration, T);
        /* The stride follows the model's stride line: root speed = ground speed x T_own / T x
         * stride(slope) / stride(0) (the walks say 120). */
        sw_walk_info wi;
        sw_walk_get_info(runs[r].walk, &wi);
        sw_model_gait g;
        double stride = 1.0, s = runs[r].slope;
        if (s != 0.0 && sw_model_get_gait(runs[r].model, s < 0.0 ? 1 : 0, &g) == SW_OK)
            stride = (g.stride_intercept + g.stride_slope * s) / g.stride_intercept;
        ck_assert_double_eq_tol(st.root_speed, 120.0 * wi.duration / T * stride, 1e-4);
        if (r < 4) {
            ck_assert_msg(st.cycle_duration > previous_duration, "uphill: T(%g) = %g is not longer than before",
                          (double)runs[r].slope, (double)st.cycle_duration);
            previous_duration = st.cycle_duration;
        }
        /* Each wrap is seen in the step whose interval holds it, so a single period is
         * measured within dt, the mean of 4 within dt / 4. */
        double worst = measure_period(runs[r].model, runs[r].walk, runs[r].slope, dt, &mean);
        fprintf(stderr, "character period: slope %5.1f: T %.6f s, measured mean %.6f s, worst single error %.2g s\n",
                (double)runs[r].slope, T, mean, worst);
        ck_assert_msg(worst <= (double)dt * (1.0 + 1e-6), "slope %g: a period off by %g s", (double)runs[r].slope,
                      worst);
        ck_assert_msg(fabs(mean - T) <= (double)dt / 4.0 + 1e-9, "slope %g: mean period %g, expected %g",
                      (double)runs[r].slope, mean, T);
    }
}
END_TEST

START_TEST(test_phase_continuity) {
    /* Steps of the slope (and so of the period) never move the phase by more than dt / T of
     * the new slope: only the rate changes. The float state phase is within 6e-8 each. */
    const float dt = 1.0f / 60.0f;
    const float schedule[] = {0.0f, 20.0f, 5.0f, 30.0f, 100.0f, NAN, -5.0f, 12.5f};
    sw_character *ch = make_character(fx.up, fx.up_walk, 0.9f, 0.0f);
    sw_character_state st;
    sw_character_get_state(ch, &st);
    float previous = st.phase;
    double T_min = expected_period(fx.up, fx.up_walk, 0.0), worst = 0.0;
    for (int i = 0; i < 8 * 30; i++) {
        sw_character_update(ch, dt, schedule[i / 30]);
        sw_character_get_state(ch, &st);
        double step = (double)st.phase - (double)previous;
        if (step < 0.0) step += 1.0;
        double want = (double)dt / expected_period(fx.up, fx.up_walk, st.slope);
        worst = fmax(worst, fabs(step - want));
        ck_assert_msg(step <= (double)dt / T_min + 2e-7, "frame %d: the phase jumped by %g", i, step);
        previous = st.phase;
    }
    ck_assert_msg(worst < 2e-7, "a phase step differs from dt / T(slope) by %g", worst);
    sw_character_destroy(ch);
}
END_TEST

/* ---------------------------------------------------------------------------------------
 * 4. Slope ramps and steps give no pop
 * ------------------------------------------------------------------------------------- */

/* What bounds a frame-to-frame change of the pose P(p, s) = own(p) + s D(w(p)), per channel:
 *   P(p1, s1) - P(p0, s0) = [P(p1, s1) - P(p0, s1)] + (s1 - s0) D(w(p0)),
 * so |change| <= |p1 - p0| max|dP/dp at s1| + |s1 - s0| max|D|. The pose is smooth in p across
 * the seam too (docs/runtime.md), so the bound needs no term for a wrap. max|dP/dp| comes from
 * the independent reference_pose, differenced at 1/8 of an own frame over the whole cycle at
 * the slopes the test uses, with a tenth of margin for the spacing. It is the walk's own
 * bound: a pop (a phase jump, a misplaced warp, a side switched at the wrong time, a seam)
 * breaks it. */
typedef struct jump_bound {
    double *rate[2]; /* C each: max |dP/dp| (per cycle) at slope 0 and at 20 */
    double *max_D;   /* C */
} jump_bound;

static void jump_bound_make(const sw_model *model, const sw_walk *walk, int side, jump_bound *b) {
    const int C = fx.C, N = fx.own.frames, M = fx.up_info.frame_count;
    double *all = calloc(3 * (size_t)C, sizeof *all);
    b->rate[0] = all;
    b->rate[1] = all + C;
    b->max_D = all + 2 * C;
    const float *D = sw_model_direction(model, side);
    ck_assert_ptr_nonnull(D);
    for (int c = 0; c < C; c++)
        for (int m = 0; m < M; m++) b->max_D[c] = fmax(b->max_D[c], fabs(D[(size_t)m * C + c]));
    double *p0 = malloc((size_t)C * sizeof *p0), *p1 = malloc((size_t)C * sizeof *p1);
    const int steps = 8 * (N - 1);
    for (int k = 0; k < 2; k++) {
        double slope = k ? 20.0 : 0.0;
        reference_pose(model, walk, 0.0, slope, p0);
        for (int i = 1; i <= steps; i++) {
            reference_pose(model, walk, (double)i / steps, slope, p1);
            for (int c = 0; c < C; c++) b->rate[k][c] = fmax(b->rate[k][c], 1.1 * fabs(p1[c] - p0[c]) * steps);
            memcpy(p0, p1, (size_t)C * sizeof *p0);
        }
    }
    free(p0);
    free(p1);
}

/* Runs `frames` frames of the slope schedule (0..20 degrees) at 60 Hz and returns the
 * largest ratio of a frame-to-frame change to its bound (over channels and frames); *largest
 * gets the largest change itself, used[i] (frames values) the slope in use after frame i
 * (used[0]: at creation). max|dP/dp| at s1 is taken linearly between its values at 0 and 20
 * (P is linear in s, so |dP/dp| is at most that). The float margin: 1e-3 degrees (a few float
 * roundings of values < 360). */
static double ramp_run(const sw_model *model, const sw_walk *walk, float smoothing, const float *slopes, int frames,
                       double *largest, double *used) {
    const int C = fx.C;
    const float dt = 1.0f / 60.0f;
    jump_bound b;
    jump_bound_make(model, walk, 0, &b);
    sw_character_desc cd = {0};
    cd.walk = walk;
    cd.smoothing_time = smoothing;
    cd.start_slope = slopes[0];
    sw_character *ch = NULL;
    ck_assert_int_eq(sw_character_create(model, &cd, &ch), SW_OK);
    float *prev = malloc((size_t)C * sizeof *prev), *pose = malloc((size_t)C * sizeof *pose);
    sw_character_state st;
    sw_character_get_state(ch, &st);
    sw_character_pose(ch, prev, (size_t)fx.C);
    double s0 = st.slope, worst = 0.0;
    *largest = 0.0;
    used[0] = s0;
    for (int i = 1; i < frames; i++) {
        sw_character_update(ch, dt, slopes[i]);
        sw_character_get_state(ch, &st);
        sw_character_pose(ch, pose, (size_t)fx.C);
        double s1 = st.slope;
        used[i] = s1;
        ck_assert(s1 >= 0.0 && s1 <= 20.0);
        double dp = (double)dt / expected_period(model, walk, s1), u = s1 / 20.0;
        for (int c = 0; c < C; c++) {
            double rate = (1.0 - u) * b.rate[0][c] + u * b.rate[1][c];
            double bound = dp * rate + fabs(s1 - s0) * b.max_D[c] + 1e-3;
            double change = fabs(pose[c] - prev[c]);
            ck_assert_msg(change <= bound, "frame %d channel %d: a jump of %g degrees, the bound is %g", i, c, change,
                          bound);
            worst = fmax(worst, change / bound);
            *largest = fmax(*largest, change);
        }
        memcpy(prev, pose, (size_t)C * sizeof *pose);
        s0 = s1;
    }
    free(prev);
    free(pose);
    free(b.rate[0]);
    sw_character_destroy(ch);
    return worst;
}

/* The largest |x[i+1] - x[i]| and |x[i+1] - 2 x[i] + x[i-1]| over a sequence. */
static void differences(const double *x, int n, double *first, double *second) {
    *first = *second = 0.0;
    for (int i = 0; i + 1 < n; i++) *first = fmax(*first, fabs(x[i + 1] - x[i]));
    for (int i = 1; i + 1 < n; i++) *second = fmax(*second, fabs(x[i + 1] - 2.0 * x[i] + x[i - 1]));
}

/* A slope ramp 0 -> 20 degrees over 1 s, then held, at 60 Hz: every frame's pose change stays
 * within the walk's own bound (ramp_run asserts it per channel and frame), with and without
 * smoothing, and so does a constant 20. What smoothing adds is asserted on the slope in use:
 * - unsmoothed, the slope follows the ramp at once: 1/3 degree per frame, and its rate jumps by
 *   1/3 degree per frame at the ramp's start and end (the second difference);
 * - smoothed (critically damped, omega = 2 / 0.2 s = 10 / s), the slope is never above 20,
 *   never falls, and never moves faster than the ramp (a critically damped filter following a
 *   ramp of rate r from rest moves at r (1 - (1 + omega t) e^(-omega t)) < r); its rate changes
 *   by at most r omega / e x dt^2 = 20 x 10 / e / 3600 = 0.020 degree per frame per frame (the
 *   largest of r omega^2 t e^(-omega t)), asserted with 50 % for the discrete steps and the
 *   filter's rational decay: under 0.03, against the unsmoothed 0.33;
 * - it settles: 2 s after the ramp ends (10 time constants) it is within 0.01 of 20. */
START_TEST(test_slope_ramp_no_pop) {
    enum { FRAMES = 180 };
    const double rate = 20.0 / 60.0; /* degrees per frame */
    float ramp[FRAMES], constant[FRAMES];
    double used_ramp[FRAMES], used_smooth[FRAMES], used_constant[FRAMES];
    for (int i = 0; i < FRAMES; i++) {
        ramp[i] = i < 60 ? 20.0f * (float)i / 60.0f : 20.0f; /* 0 -> 20 over 1 s, then held */
        constant[i] = 20.0f;
    }
    double largest_ramp, largest_smooth, largest_constant;
    double ratio_ramp = ramp_run(fx.up, fx.up_walk, 0.0f, ramp, FRAMES, &largest_ramp, used_ramp);
    double ratio_smooth = ramp_run(fx.up, fx.up_walk, 0.2f, ramp, FRAMES, &largest_smooth, used_smooth);
    double ratio_constant = ramp_run(fx.up, fx.up_walk, 0.0f, constant, FRAMES, &largest_constant, used_constant);
    double rate_ramp, jerk_ramp, rate_smooth, jerk_smooth, rate_constant, jerk_constant;
    differences(used_ramp, FRAMES, &rate_ramp, &jerk_ramp);
    differences(used_smooth, FRAMES, &rate_smooth, &jerk_smooth);
    differences(used_constant, FRAMES, &rate_constant, &jerk_constant);
    fprintf(stderr,
            "character ramp: largest frame change %.3f deg (ramp), %.3f (ramp, smoothed), %.3f (constant 20); "
            "largest change / bound %.2f, %.2f, %.2f; slope per frame %.4f / %.4f, its change per frame "
            "%.4f / %.4f (unsmoothed / smoothed)\n",
            largest_ramp, largest_smooth, largest_constant, ratio_ramp, ratio_smooth, ratio_constant, rate_ramp,
            rate_smooth, jerk_ramp, jerk_smooth);
    ck_assert_double_eq_tol(rate_ramp, rate, 1e-5);
    ck_assert_double_eq_tol(jerk_ramp, rate, 1e-5);
    ck_assert_double_eq_tol(rate_constant, 0.0, 1e-6);
    for (int i = 1; i < FRAMES; i++) {
        ck_assert_msg(used_smooth[i] >= used_smooth[i - 1], "frame %d: the smoothed slope fell from %g to %g", i,
                      used_smooth[i - 1], used_smooth[i]);
        ck_assert_msg(used_smooth[i] <= 20.0, "frame %d: the smoothed slope overshoots to %.9g", i, used_smooth[i]);
    }
    ck_assert_msg(rate_smooth <= rate + 1e-5, "the smoothed slope moves %g per frame, faster than the ramp", rate_smooth);
    ck_assert_msg(jerk_smooth < 0.03, "the smoothed slope's rate changes by %g per frame", jerk_smooth);
    ck_assert_double_eq_tol(used_smooth[FRAMES - 1], 20.0, 0.01);
}
END_TEST

START_TEST(test_smoothing_step) {
    /* A step 0 -> 20 through the critically damped filter (omega = 2 / smoothing_time): the
     * exact response is 20 (1 - (1 + omega t) e^(-omega t)), monotonic, never above 20, within
     * 0.01 degrees of 20 after 5 time constants (omega t = 10: 11 e^-10 = 5e-4 of the step).
     * The runtime steps with a rational approximation of the exponential (relative error
     * ~2e-4 per 60 Hz step); 0.2 degrees along the curve is far tighter than a 10% error of the time
     * constant (about 1 degree at t = 0.2 s). */
    const float tc = 0.2f, dt = 1.0f / 60.0f;
    sw_character_desc cd = {0};
    cd.walk = fx.up_walk;
    cd.smoothing_time = tc;
    sw_character *ch = NULL;
    ck_assert_int_eq(sw_character_create(fx.up, &cd, &ch), SW_OK);
    double omega = 2.0 / tc, previous = 0.0, worst = 0.0, at_5tc = -1.0;
    for (int i = 1; i <= 300; i++) {
        sw_character_update(ch, dt, 20.0f);
        sw_character_state st;
        sw_character_get_state(ch, &st);
        double t = i * (double)dt, want = 20.0 * (1.0 - (1.0 + omega * t) * exp(-omega * t));
        ck_assert_msg(st.slope >= previous, "frame %d: the slope fell from %g to %g", i, previous, (double)st.slope);
        ck_assert_msg(st.slope <= 20.0f, "frame %d: overshoot to %.9g", i, (double)st.slope);
        worst = fmax(worst, fabs(st.slope - want));
        if (i == 60) at_5tc = st.slope;
        previous = st.slope;
    }
    fprintf(stderr, "character smoothing: slope %.4f after 5 time constants, largest difference from the exact "
                    "response %.3g deg\n",
            at_5tc, worst);
    ck_assert_msg(worst < 0.2, "the filter departs from the critically damped response by %g", worst);
    ck_assert_msg(fabs(at_5tc - 20.0) < 0.05, "after 5 time constants the slope is %g", at_5tc);
    ck_assert_double_eq_tol(previous, 20.0, 1e-4);
    sw_character_destroy(ch);
}
END_TEST

/* ---------------------------------------------------------------------------------------
 * 5. The slope policy
 * ------------------------------------------------------------------------------------- */

static void pose_of(const sw_character *ch, float *out) { sw_character_pose(ch, out, (size_t)fx.C); }

START_TEST(test_policy_invalid_slope_keeps_last) {
    const int C = fx.C;
    float *a = malloc((size_t)C * sizeof *a), *b = malloc((size_t)C * sizeof *b);
    const float bad[] = {NAN, INFINITY, -INFINITY};
    for (int k = 0; k < 3; k++) {
        sw_character *ch = make_character(fx.up, fx.up_walk, 0.3f, 0.0f);
        sw_character *twin = make_character(fx.up, fx.up_walk, 0.3f, 0.0f);
        sw_character_update(ch, 0.01f, 12.0f);
        sw_character_update(twin, 0.01f, 12.0f);
        for (int i = 0; i < 20; i++) {
            sw_character_update(ch, 0.01f, bad[k]);
            sw_character_update(twin, 0.01f, 12.0f);
        }
        sw_character_state st;
        sw_character_get_state(ch, &st);
        ck_assert_float_eq(st.slope, 12.0f);
        ck_assert_int_eq(st.clamped, 0);
        pose_of(ch, a);
        pose_of(twin, b);
        ck_assert_msg(memcmp(a, b, (size_t)C * sizeof *a) == 0, "slope %g did not keep the last one", (double)bad[k]);
        sw_character_destroy(ch);
        sw_character_destroy(twin);
    }
    free(a);
    free(b);
}
END_TEST

START_TEST(test_policy_bad_dt_does_not_advance) {
    const int C = fx.C;
    float *a = malloc((size_t)C * sizeof *a), *b = malloc((size_t)C * sizeof *b);
    const float bad[] = {0.0f, -0.0f, -0.016f, -INFINITY, INFINITY, NAN};
    sw_character *ch = make_character(fx.up, fx.up_walk, 0.3f, 15.0f);
    sw_character_update(ch, 0.01f, 15.0f);
    sw_character_state before, after;
    sw_character_get_state(ch, &before);
    pose_of(ch, a);
    for (int k = 0; k < 6; k++) {
        sw_character_update(ch, bad[k], 15.0f);
        sw_character_get_state(ch, &after);
        ck_assert_msg(after.phase == before.phase, "dt %g moved the phase from %.9g to %.9g", (double)bad[k],
                      (double)before.phase, (double)after.phase);
        ck_assert_float_eq(after.slope, before.slope);
        pose_of(ch, b);
        ck_assert_msg(memcmp(a, b, (size_t)C * sizeof *a) == 0, "dt %g changed the pose", (double)bad[k]);
    }
    sw_character_destroy(ch);
    free(a);
    free(b);
}
END_TEST

START_TEST(test_state_phase_below_one) {
    /* The state's phase is in [0, 1) as the header says, also when the runtime's double phase
     * lies within a float's rounding (3e-8) of 1: start at the largest float below 1 and step
     * 4e-8 of a cycle, to 1 - 2e-8, which a plain (float) conversion rounds up to 1. */
    const float start = nextafterf(1.0f, 0.0f);
    sw_character *ch = make_character(fx.up, fx.up_walk, start, 0.0f);
    sw_character_update(ch, (float)(4e-8 * expected_period(fx.up, fx.up_walk, 0.0)), 0.0f);
    sw_character_state st;
    sw_character_get_state(ch, &st);
    ck_assert_msg(st.phase >= 0.0f && st.phase < 1.0f, "phase %.9g", (double)st.phase);
    sw_character_destroy(ch);
}
END_TEST

START_TEST(test_policy_clamp_and_extrapolation) {
    const int C = fx.C;
    const double pmax = fx.up_info.parameter_max;
    ck_assert_double_eq_tol(pmax, 20.0, 1e-9);
    const float factors[] = {0.0f, 1.0f, 2.0f, 3.5f}; /* 0: the default 1.5 */
    for (int k = 0; k < 4; k++) {
        sw_character_desc cd = {0};
        cd.walk = fx.up_walk;
        cd.extrapolation = factors[k];
        sw_character *ch = NULL;
        ck_assert_int_eq(sw_character_create(fx.up, &cd, &ch), SW_OK);
        double limit = (factors[k] == 0.0f ? 1.5 : (double)factors[k]) * pmax;
        sw_character_state st;
        sw_character_update(ch, 0.01f, 100.0f);
        sw_character_get_state(ch, &st);
        ck_assert_double_eq_tol(st.slope, limit, 1e-5);
        ck_assert_int_eq(st.clamped, 1);
        /* Just inside the limit: extrapolated, not clamped. */
        sw_character_update(ch, 0.01f, (float)(limit - 0.5));
        sw_character_get_state(ch, &st);
        ck_assert_double_eq_tol(st.slope, limit - 0.5, 1e-5);
        ck_assert_int_eq(st.clamped, 0);
        sw_character_destroy(ch);
    }
    /* The clamped pose is the pose at the limit. */
    float *a = malloc((size_t)C * sizeof *a), *b = malloc((size_t)C * sizeof *b);
    sw_character *ch = make_character(fx.up, fx.up_walk, 0.4f, 100.0f);
    sw_character *at = make_character(fx.up, fx.up_walk, 0.4f, 30.0f);
    sw_character_state st;
    sw_character_get_state(ch, &st);
    ck_assert_int_eq(st.clamped, 1);
    ck_assert_float_eq(st.slope, 30.0f);
    pose_of(ch, a);
    pose_of(at, b);
    ck_assert(memcmp(a, b, (size_t)C * sizeof *a) == 0);
    sw_character_destroy(ch);
    sw_character_destroy(at);
    free(a);
    free(b);
}
END_TEST

START_TEST(test_policy_downhill) {
    const int C = fx.C;
    float *level = malloc((size_t)C * sizeof *level), *pose = malloc((size_t)C * sizeof *pose);
    float *up10 = malloc((size_t)C * sizeof *up10);
    double worst_level = 0.0, worst_mirror = 0.0;
    for (int j = 0; j < 50; j++) {
        float p = (float)j / 50.0f;
        /* Uphill-only model: any negative slope is level walking, bit for bit. */
        sw_character *ch = make_character(fx.up, fx.up_walk, p, -10.0f);
        sw_character *flat = make_character(fx.up, fx.up_walk, p, 0.0f);
        sw_character_state st;
        sw_character_get_state(ch, &st);
        ck_assert_float_eq(st.slope, 0.0f);
        ck_assert_int_eq(st.clamped, 1);
        ck_assert_float_eq(st.cycle_duration, (float)expected_period(fx.up, fx.up_walk, 0.0));
        pose_of(ch, pose);
        pose_of(flat, level);
        ck_assert_msg(memcmp(pose, level, (size_t)C * sizeof *pose) == 0, "phase %g: -10 is not level", (double)p);
        sw_character_update(ch, 0.02f, -25.0f);
        sw_character_update(flat, 0.02f, 0.0f);
        pose_of(ch, pose);
        pose_of(flat, level);
        ck_assert(memcmp(pose, level, (size_t)C * sizeof *pose) == 0);
        sw_character_destroy(ch);
        sw_character_destroy(flat);
        /* Two-sided model: -10 uses the downhill lines, which are not uphill reversed. */
        ch = make_character(fx.two, fx.two_walk, p, -10.0f);
        flat = make_character(fx.two, fx.two_walk, p, 0.0f);
        sw_character *up = make_character(fx.two, fx.two_walk, p, 10.0f);
        sw_character_get_state(ch, &st);
        ck_assert_float_eq(st.slope, -10.0f);
        ck_assert_int_eq(st.clamped, 0);
        pose_of(ch, pose);
        pose_of(flat, level);
        pose_of(up, up10);
        for (int c = 0; c < C; c++) {
            worst_level = fmax(worst_level, fabs(pose[c] - level[c]));
            /* The mirrored uphill pose: level - (up10 - level). */
            worst_mirror = fmax(worst_mirror, fabs(pose[c] - (2.0 * level[c] - up10[c])));
        }
        sw_character_destroy(ch);
        sw_character_destroy(flat);
        sw_character_destroy(up);
    }
    fprintf(stderr, "character downhill: -10 deg differs from level by up to %.2f deg, from mirrored +10 by %.2f deg\n",
            worst_level, worst_mirror);
    /* Degrees, not rounding: the generator's downhill walks differ from level (shorter
     * steps, more knee flexion) and are not uphill reversed. */
    ck_assert_msg(worst_level > 1.0, "downhill pose within %g of level", worst_level);
    ck_assert_msg(worst_mirror > 1.0, "downhill pose within %g of the mirrored uphill pose", worst_mirror);
    /* The downhill limit: 1.5 x parameter_min. */
    sw_character *ch = make_character(fx.two, fx.two_walk, 0.0f, -100.0f);
    sw_character_state st;
    sw_character_get_state(ch, &st);
    ck_assert_double_eq_tol(st.slope, 1.5 * fx.two_info.parameter_min, 1e-5);
    ck_assert_int_eq(st.clamped, 1);
    sw_character_destroy(ch);
    free(level);
    free(pose);
    free(up10);
}
END_TEST

START_TEST(test_policy_extreme_inputs_finite) {
    const int C = fx.C, J = fx.J;
    float *pose = malloc((size_t)C * sizeof *pose);
    float (*q)[4] = malloc((size_t)J * sizeof *q);
    const float slopes[] = {1e30f, -1e30f, FLT_MAX, -FLT_MAX, 1e-40f, -1e-40f, FLT_MIN, 0.0f, -0.0f, NAN, 29.999f};
    const float dts[] = {1e30f, FLT_MAX, 1e-40f, FLT_MIN, 1e-7f, 3600.0f, 0.016f, -1e30f};
    const sw_model *models[2] = {fx.up, fx.two};
    const sw_walk *walks[2] = {fx.up_walk, fx.two_walk};
    for (int m = 0; m < 2; m++)
        for (int limits = 0; limits < 2; limits++)
            for (int smooth = 0; smooth < 2; smooth++) {
                sw_character_desc cd = {0};
                cd.walk = walks[m];
                cd.limits = limits;
                cd.smoothing_time = smooth ? 0.2f : 0.0f;
                cd.extrapolation = 100.0f;
                cd.start_slope = 1e30f;
                sw_character *ch = NULL;
                ck_assert_int_eq(sw_character_create(models[m], &cd, &ch), SW_OK);
                for (size_t i = 0; i < sizeof slopes / sizeof slopes[0]; i++)
                    for (size_t k = 0; k < sizeof dts / sizeof dts[0]; k++) {
                        sw_character_update(ch, dts[k], slopes[i]);
                        sw_character_state st;
                        sw_character_get_state(ch, &st);
                        ck_assert(st.phase >= 0.0f && st.phase < 1.0f);
                        ck_assert(isfinite(st.slope) && isfinite(st.cycle_duration) && isfinite(st.root_speed));
                        ck_assert(st.cycle_duration > 0.0f);
                        sw_character_pose(ch, pose, (size_t)fx.C);
                        for (int c = 0; c < C; c++)
                            ck_assert_msg(isfinite(pose[c]), "model %d slope %g dt %g: channel %d is %g", m,
                                          (double)slopes[i], (double)dts[k], c, (double)pose[c]);
                        float root[3];
                        ck_assert_int_eq(sw_character_pose_quat(ch, q[0], 4 * (size_t)J, root), SW_OK);
                        for (int j = 0; j < J; j++)
                            for (int e = 0; e < 4; e++) ck_assert(isfinite(q[j][e]));
                        for (int e = 0; e < 3; e++) ck_assert(isfinite(root[e]));
                        ck_assert_int_eq(
                            sw_character_pose_additive(ch, SW_ADDITIVE_PRE_MULTIPLY, q[0], 4 * (size_t)J, root), SW_OK);
                        for (int j = 0; j < J; j++)
                            for (int e = 0; e < 4; e++) ck_assert(isfinite(q[j][e]));
                        for (int e = 0; e < 3; e++) ck_assert(isfinite(root[e]));
                    }
                sw_character_destroy(ch);
            }
    free(pose);
    free(q);
}
END_TEST

/* ---------------------------------------------------------------------------------------
 * 6. Limits
 * ------------------------------------------------------------------------------------- */

/* The limits at slope 1000 (extrapolated 100x): every channel within the fitted range and the
 * character's own, widened by the default margin of 10 degrees; without limits the same poses
 * go far outside (the setup does test something). */
START_TEST(test_limits) {
    const int C = fx.C, N = fx.own.frames;
    const float *ranges = sw_model_channel_ranges(fx.up), *own = sw_walk_cycle(fx.up_walk);
    double *lo = malloc((size_t)C * sizeof *lo), *hi = malloc((size_t)C * sizeof *hi);
    const double margin = 10.0; /* the default limit_margin */
    for (int c = 0; c < C; c++) {
        lo[c] = ranges[2 * c];
        hi[c] = ranges[2 * c + 1];
        for (int f = 0; f < N; f++) {
            lo[c] = fmin(lo[c], own[(size_t)f * C + c]);
            hi[c] = fmax(hi[c], own[(size_t)f * C + c]);
        }
        lo[c] -= margin;
        hi[c] += margin;
    }
    float *on = malloc((size_t)C * sizeof *on), *off = malloc((size_t)C * sizeof *off);
    double excess_off = 0.0, excess_on = 0.0;
    long outside_off = 0, at_bound_on = 0;
    for (int j = 0; j < 200; j++) {
        float p = (float)j / 200.0f;
        sw_character_desc cd = {0};
        cd.walk = fx.up_walk;
        cd.extrapolation = 100.0f;
        cd.start_phase = p;
        cd.start_slope = 1000.0f;
        sw_character *a = NULL, *b = NULL;
        cd.limits = 1;
        ck_assert_int_eq(sw_character_create(fx.up, &cd, &a), SW_OK);
        cd.limits = 0;
        ck_assert_int_eq(sw_character_create(fx.up, &cd, &b), SW_OK);
        sw_character_state st;
        sw_character_get_state(a, &st);
        ck_assert_float_eq(st.slope, 1000.0f); /* 1000 < 100 x 20: extrapolated, not clamped */
        sw_character_pose(a, on, (size_t)fx.C);
        sw_character_pose(b, off, (size_t)fx.C);
        for (int c = 0; c < C; c++) {
            /* The bounds are formed in float in the runtime: 1e-4 covers their rounding. */
            double e_on = fmax(lo[c] - on[c], on[c] - hi[c]), e_off = fmax(lo[c] - off[c], off[c] - hi[c]);
            excess_on = fmax(excess_on, e_on);
            excess_off = fmax(excess_off, e_off);
            outside_off += e_off > 1e-4;
            at_bound_on += fabs(e_on) < 1e-4;
        }
        sw_character_destroy(a);
        sw_character_destroy(b);
    }
    fprintf(stderr, "character limits: at slope 1000, off: %ld channel-frames outside by up to %.0f deg; on: largest "
                    "excess %.2g, %ld at a bound\n",
            outside_off, excess_off, excess_on, at_bound_on);
    ck_assert_msg(excess_on <= 1e-4, "limits on: a channel %g outside its range", excess_on);
    ck_assert_msg(outside_off > 0 && excess_off > 100.0, "the setup does not exceed the range (%g)", excess_off);
    ck_assert(at_bound_on > 0);
    free(lo);
    free(hi);
    free(on);
    free(off);
}
END_TEST

/* Within the fitted range the limits leave the pose alone: the 20-degree walk of a person in
 * the set stays within the data's range plus 10 degrees. */
START_TEST(test_limits_leave_in_range) {
    const int C = fx.C;
    float *on = malloc((size_t)C * sizeof *on), *off = malloc((size_t)C * sizeof *off);
    double changed = 0.0;
    for (int j = 0; j < 50; j++) {
        sw_character_desc cd = {0};
        cd.walk = fx.up_walk;
        cd.start_phase = (float)j / 50.0f;
        cd.start_slope = 20.0f;
        sw_character *a = NULL, *b = NULL;
        cd.limits = 1;
        ck_assert_int_eq(sw_character_create(fx.up, &cd, &a), SW_OK);
        cd.limits = 0;
        ck_assert_int_eq(sw_character_create(fx.up, &cd, &b), SW_OK);
        sw_character_pose(a, on, (size_t)fx.C);
        sw_character_pose(b, off, (size_t)fx.C);
        changed = fmax(changed, max_abs_diff(on, off, C));
        sw_character_destroy(a);
        sw_character_destroy(b);
    }
    ck_assert_msg(changed == 0.0, "limits changed an in-range 20-degree pose by %g", changed);
    free(on);
    free(off);
}
END_TEST

/* The character's own range counts too: a character that holds an arm 60 degrees further out
 * than anyone in the data (channel 9 is Spine, unweighted; 50: an arm channel) keeps its level
 * walk exactly under limits. */
START_TEST(test_limits_keep_own_range) {
    const int C = fx.C, N = fx.own.frames;
    const float *ranges = sw_model_channel_ranges(fx.up), *own = sw_walk_cycle(fx.up_walk);
    const double margin = 10.0; /* the default limit_margin */
    float *on = malloc((size_t)C * sizeof *on);
    float *odd = malloc((size_t)N * C * sizeof *odd);
    memcpy(odd, fx.own.values, (size_t)N * C * sizeof *odd);
    int shifted[2] = {9, 50};
    for (int k = 0; k < 2; k++) {
        ck_assert_double_gt(fx.own.values[shifted[k]] + 60.0, ranges[2 * shifted[k] + 1] + margin);
        for (int f = 0; f < N; f++) odd[(size_t)f * C + shifted[k]] += 60.0f;
    }
    cycle_data odd_cycle = {N, fx.own.rate, odd};
    sw_walk_desc bind = bind_desc(&odd_cycle);
    sw_character_desc cd = {0};
    cd.bind = &bind;
    cd.limits = 1;
    sw_character *ch = NULL;
    ck_assert_int_eq(sw_character_create(fx.up, &cd, &ch), SW_OK);
    /* Closing is the same for a cycle shifted by a constant: the odd walk plays the closed
     * own walk shifted. */
    for (int f = 0; f < N; f++)
        for (int c = 0; c < C; c++) odd[(size_t)f * C + c] += own[(size_t)f * C + c] - fx.own.values[(size_t)f * C + c];
    for (int f = 0; f < N - 1; f++) {
        sw_character_pose(ch, on, (size_t)fx.C);
        ck_assert_msg(max_abs_diff(on, odd + (size_t)f * C, C) < 1e-4, "frame %d: the own walk was clamped", f);
        sw_character_update(ch, (float)(1.0 / fx.own.rate), 0.0f);
    }
    sw_character_destroy(ch);
    free(odd);
    free(on);
}
END_TEST

/* ---------------------------------------------------------------------------------------
 * 7. Allocation: only create allocates, through the desc's allocator
 * ------------------------------------------------------------------------------------- */

typedef struct counting {
    long allocs, frees, fail_at; /* fail_at: the allocation (1-based) that returns NULL; 0 never */
    size_t sizes[2];             /* the first two blocks' sizes */
} counting;

static void *count_alloc(size_t size, void *user) {
    counting *c = user;
    if (c->allocs < 2) c->sizes[c->allocs] = size;
    c->allocs++;
    if (c->fail_at == c->allocs) return NULL;
    return malloc(size);
}

static void count_free(void *ptr, void *user) {
    counting *c = user;
    c->frees++;
    free(ptr);
}

/* A character binding its own walk through the counting allocator `own`: two blocks, the
 * character (with its walk) and the DTW scratch, freed before returning; the sizes are what
 * sw_character_memory_size says. */
static sw_character *create_own_character(counting *own) {
    sw_walk_desc bind = bind_desc(&fx.own);
    sw_character_desc cd = {0};
    cd.bind = &bind;
    cd.limits = 1;
    cd.smoothing_time = 0.1f;
    cd.allocator = (sw_allocator){count_alloc, count_free, own};
    sw_character *a = NULL;
    ck_assert_int_eq(sw_character_create(fx.up, &cd, &a), SW_OK);
    ck_assert_int_eq(own->allocs, 2);
    ck_assert_int_eq(own->frees, 1);
    size_t bytes = 0, scratch = 0;
    ck_assert_int_eq(sw_character_memory_size(fx.up, &cd, &bytes, &scratch), SW_OK);
    ck_assert_uint_eq(bytes, own->sizes[0]);
    ck_assert_uint_eq(scratch, own->sizes[1]);
    return a;
}

/* A walk through the counting allocator `count`: the block and the scratch sw_walk_memory_size
 * says, the block within a kilobyte above the header's formula. */
static sw_walk *create_counted_walk(counting *count) {
    sw_walk_desc wd = bind_desc(&fx.own);
    wd.ground_speed = 100.0f;
    wd.allocator = (sw_allocator){count_alloc, count_free, count};
    sw_walk *walk = NULL;
    ck_assert_int_eq(sw_walk_create(fx.up, &wd, &walk), SW_OK);
    ck_assert_int_eq(count->allocs, 2);
    ck_assert_int_eq(count->frees, 1);
    size_t bytes = 0, scratch = 0;
    ck_assert_int_eq(sw_walk_memory_size(fx.up, fx.own.frames, &bytes, &scratch), SW_OK);
    ck_assert_uint_eq(bytes, count->sizes[0]);
    ck_assert_uint_eq(scratch, count->sizes[1]);
    /* The header's formula: 4 (N + 2) C + 8 M + 8 N + 8 C + 12 J, each array rounded up to 16,
     * plus the walk's own struct with its legs (under a kilobyte). */
    size_t N = (size_t)fx.own.frames, Cs = (size_t)fx.C, M = (size_t)fx.up_info.frame_count;
#define UP16(n) (((n) + 15u) & ~(size_t)15u)
    size_t arrays = UP16(4 * (N + 2) * Cs) + UP16(8 * M) + 2 * UP16(4 * N) + UP16(8 * Cs) + UP16(12 * (size_t)fx.J);
#undef UP16
    ck_assert_uint_gt(bytes, arrays);
    ck_assert_uint_lt(bytes, arrays + 1024);
    return walk;
}

/* A character sharing `walk`, through the counting allocator `shared`: one block, no scratch. */
static sw_character *create_shared_character(const sw_walk *walk, counting *shared) {
    sw_character_desc sd = {0};
    sd.walk = walk;
    sd.limits = 1;
    sd.allocator = (sw_allocator){count_alloc, count_free, shared};
    sw_character *b = NULL;
    ck_assert_int_eq(sw_character_create(fx.up, &sd, &b), SW_OK);
    ck_assert_int_eq(shared->allocs, 1);
    ck_assert_int_eq(shared->frees, 0);
    size_t bytes = 0, scratch = 0;
    ck_assert_int_eq(sw_character_memory_size(fx.up, &sd, &bytes, &scratch), SW_OK);
    ck_assert_uint_eq(bytes, shared->sizes[0]);
    ck_assert_uint_eq(scratch, 0);
    return b;
}

/* 10000 frames of every per-frame call on a and b, and a pose job over both every 100th. */
static void play_every_per_frame_call(sw_character *a, sw_character *b) {
    const int C = fx.C, J = fx.J;
    float *pose = malloc(2 * (size_t)C * sizeof *pose);
    float (*q)[4] = malloc((size_t)J * sizeof *q);
    sw_character *both[2] = {a, b};
    float slopes[2];
    sw_pose_job job = {0};
    job.characters = both;
    job.count = 2;
    job.slopes = slopes;
    job.dt = 1.0f / 60.0f;
    job.out_channels = pose;
    job.out_capacity = 2 * (size_t)C;
    job.stride = (size_t)C;
    for (int i = 0; i < 10000; i++) {
        float slope = 15.0f + 20.0f * sinf(0.01f * (float)i);
        sw_character_update(a, 1.0f / 60.0f, slope);
        sw_character_update(b, 1.0f / 60.0f, -slope);
        sw_character_pose(a, pose, (size_t)fx.C);
        sw_character_pose(b, pose, (size_t)fx.C);
        float root[3];
        sw_character_pose_quat(a, q[0], 4 * (size_t)J, root);
        sw_character_pose_additive(b, SW_ADDITIVE_POST_MULTIPLY, q[0], 4 * (size_t)J, root);
        sw_character_set_phase(a, 0.001f * (float)i);
        sw_character_advance_phase(b, 0.01f);
        sw_character_update_slope(b, 1.0f / 60.0f, slope);
        sw_character_sync(a, b);
        sw_character_state st;
        sw_character_get_state(b, &st);
        slopes[0] = slope;
        slopes[1] = slope * 0.5f;
        if (i % 100 == 0) ck_assert_int_eq(sw_pose_job_run(&job), SW_OK);
    }
    free(pose);
    free(q);
}

START_TEST(test_no_allocation_per_frame) {
    counting own = {0}, shared = {0}, walk_count = {0};
    sw_character *a = create_own_character(&own);
    sw_walk *walk = create_counted_walk(&walk_count);
    sw_character *b = create_shared_character(walk, &shared);
    play_every_per_frame_call(a, b);
    ck_assert_int_eq(own.allocs, 2);
    ck_assert_int_eq(own.frees, 1);
    ck_assert_int_eq(shared.allocs, 1);
    ck_assert_int_eq(shared.frees, 0);
    ck_assert_int_eq(walk_count.allocs, 2);
    sw_character_destroy(a);
    sw_character_destroy(b);
    sw_walk_destroy(walk);
    ck_assert_int_eq(own.frees, 2);
    ck_assert_int_eq(shared.frees, 1);
    ck_assert_int_eq(walk_count.frees, 2);
}
END_TEST

/* A failing allocator: out of memory at either allocation of a character binding its own walk
 * and of a shared walk, the handle reset to NULL and everything handed out given back. */
START_TEST(test_create_out_of_memory) {
    sw_walk_desc bind = bind_desc(&fx.own);
    sw_character_desc cd = {0};
    cd.bind = &bind;
    cd.limits = 1;
    cd.smoothing_time = 0.1f;
    sw_walk_desc wd = bind_desc(&fx.own);
    wd.ground_speed = 100.0f;
    for (long fail = 1; fail <= 2; fail++) {
        counting c = {0, 0, fail};
        cd.allocator = (sw_allocator){count_alloc, count_free, &c};
        sw_character *x = (sw_character *)&c; /* must be reset to NULL */
        ck_assert_int_eq(sw_character_create(fx.up, &cd, &x), SW_ERROR_OUT_OF_MEMORY);
        ck_assert_ptr_null(x);
        ck_assert_int_eq(c.allocs, fail);
        ck_assert_int_eq(c.frees, fail - 1); /* everything that was handed out came back */
        counting w = {0, 0, fail};
        wd.allocator = (sw_allocator){count_alloc, count_free, &w};
        sw_walk *y = (sw_walk *)&w;
        ck_assert_int_eq(sw_walk_create(fx.up, &wd, &y), SW_ERROR_OUT_OF_MEMORY);
        ck_assert_ptr_null(y);
        ck_assert_int_eq(w.frees, fail - 1);
    }
}
END_TEST

/* ---------------------------------------------------------------------------------------
 * 8. Threads: disjoint characters over one model and one walk, bit for bit
 * ------------------------------------------------------------------------------------- */

enum { THREADS = 4, PER_THREAD = 64, THREAD_FRAMES = 500 };

static uint64_t fnv1a(uint64_t h, const void *data, size_t size) {
    const unsigned char *p = data;
    for (size_t i = 0; i < size; i++) h = (h ^ p[i]) * 1099511628211ull;
    return h;
}

typedef struct thread_work {
    sw_character **characters;
    int first, count;  /* global indices first..first+count-1 */
    uint64_t *hashes;  /* one per character */
    float *last;       /* count x C: the last pose */
} thread_work;

static float thread_slope(int character, int frame) {
    return 5.0f + 15.0f * sinf(0.031f * (float)frame + 0.7f * (float)character);
}

static void *thread_run(void *arg) {
    thread_work *w = arg;
    const int C = fx.C, J = fx.J;
    float *pose = malloc((size_t)C * sizeof *pose);
    float (*q)[4] = malloc((size_t)J * sizeof *q);
    for (int f = 0; f < THREAD_FRAMES; f++) {
        float dt = (1.0f + 0.2f * sinf((float)f)) / 60.0f;
        for (int i = 0; i < w->count; i++) {
            sw_character *ch = w->characters[i];
            int id = w->first + i;
            sw_character_update(ch, dt, thread_slope(id, f));
            sw_character_pose(ch, pose, (size_t)fx.C);
            w->hashes[i] = fnv1a(w->hashes[i], pose, (size_t)C * sizeof *pose);
            float root[3];
            sw_character_pose_quat(ch, q[0], 4 * (size_t)J, root);
            w->hashes[i] = fnv1a(w->hashes[i], q, (size_t)J * sizeof *q);
            w->hashes[i] = fnv1a(w->hashes[i], root, sizeof root);
            sw_character_pose_additive(ch, SW_ADDITIVE_PRE_MULTIPLY, q[0], 4 * (size_t)J, root);
            w->hashes[i] = fnv1a(w->hashes[i], q, (size_t)J * sizeof *q);
            w->hashes[i] = fnv1a(w->hashes[i], root, sizeof root);
            if (f == THREAD_FRAMES - 1) sw_character_pose(ch, w->last + (size_t)i * C, (size_t)fx.C);
        }
    }
    free(pose);
    free(q);
    return NULL;
}

static void make_crowd(sw_character **out, int count) {
    for (int i = 0; i < count; i++) {
        sw_character_desc cd = {0};
        cd.walk = fx.two_walk;
        cd.start_phase = (float)i / (float)count;
        cd.start_slope = thread_slope(i, 0);
        cd.smoothing_time = i % 3 == 0 ? 0.25f : 0.0f;
        cd.limits = i % 2;
        ck_assert_int_eq(sw_character_create(fx.two, &cd, &out[i]), SW_OK);
    }
}

START_TEST(test_threads_bit_identical) {
    enum { TOTAL = THREADS * PER_THREAD };
    const int C = fx.C;
    sw_character **par = malloc(TOTAL * sizeof *par), **seq = malloc(TOTAL * sizeof *seq);
    uint64_t *h_par = malloc(TOTAL * sizeof *h_par), *h_seq = malloc(TOTAL * sizeof *h_seq);
    float *l_par = malloc((size_t)TOTAL * C * sizeof *l_par), *l_seq = malloc((size_t)TOTAL * C * sizeof *l_seq);
    for (int i = 0; i < TOTAL; i++) h_par[i] = h_seq[i] = 1469598103934665603ull;
    make_crowd(par, TOTAL);
    make_crowd(seq, TOTAL);

    thread_work single = {seq, 0, TOTAL, h_seq, l_seq};
    thread_run(&single);

    pthread_t threads[THREADS];
    thread_work work[THREADS];
    for (int t = 0; t < THREADS; t++) {
        work[t] = (thread_work){par + t * PER_THREAD, t * PER_THREAD, PER_THREAD, h_par + t * PER_THREAD,
                                l_par + (size_t)t * PER_THREAD * C};
        ck_assert_int_eq(pthread_create(&threads[t], NULL, thread_run, &work[t]), 0);
    }
    for (int t = 0; t < THREADS; t++) ck_assert_int_eq(pthread_join(threads[t], NULL), 0);

    for (int i = 0; i < TOTAL; i++) ck_assert_msg(h_par[i] == h_seq[i], "character %d differs across threads", i);
    ck_assert(memcmp(l_par, l_seq, (size_t)TOTAL * C * sizeof *l_par) == 0);
    /* The crowd is not all alike: different phases give different poses. */
    ck_assert(max_abs_diff(l_seq, l_seq + C, C) > 0.1);
    for (int i = 0; i < TOTAL; i++) {
        sw_character_state a, b;
        sw_character_get_state(par[i], &a);
        sw_character_get_state(seq[i], &b);
        ck_assert(memcmp(&a, &b, sizeof a) == 0);
        sw_character_destroy(par[i]);
        sw_character_destroy(seq[i]);
    }
    free(par);
    free(seq);
    free(h_par);
    free(h_seq);
    free(l_par);
    free(l_seq);
}
END_TEST

/* ---------------------------------------------------------------------------------------
 * 9. The batch job
 * ------------------------------------------------------------------------------------- */

/* A job over count characters writing rows of stride floats into out (capacity floats). */
static sw_pose_job make_job(sw_character *const *characters, size_t count, const float *slopes, float dt, float *out,
                            size_t capacity, size_t stride) {
    sw_pose_job job = {0};
    job.characters = characters;
    job.count = count;
    job.slopes = slopes;
    job.dt = dt;
    job.out_channels = out;
    job.out_capacity = capacity;
    job.stride = stride;
    return job;
}

START_TEST(test_job_equals_single_calls) {
    enum { COUNT = 16, PAD = 5 };
    const int C = fx.C, stride = C + PAD;
    sw_character *job_chars[COUNT], *single[COUNT];
    make_crowd(job_chars, COUNT);
    make_crowd(single, COUNT);
    /* exactly the rows the job writes: the last row has no padding, so ASan sees any write past it */
    const size_t capacity = (size_t)(COUNT - 1) * stride + C;
    float *out = malloc(capacity * sizeof *out), *pose = malloc((size_t)C * sizeof *pose);
    float slopes[COUNT], last[COUNT], phases[COUNT];
    for (int f = 0; f < 300; f++) {
        for (int i = 0; i < COUNT; i++) slopes[i] = thread_slope(i, f);
        for (size_t i = 0; i < capacity; i++) out[i] = -12345.0f; /* the padding must survive */
        /* Frames 100-149: no slopes (each keeps its last); 200-219: update only; 250-269: the
         * engine sets the phases. */
        int keep = f >= 100 && f < 150, update_only = f >= 200 && f < 220, engine = f >= 250 && f < 270;
        for (int i = 0; i < COUNT; i++) phases[i] = 0.37f * (float)i + 0.011f * (float)f;
        sw_pose_job job = make_job(job_chars, COUNT, keep ? NULL : slopes, 1.0f / 60.0f, update_only ? NULL : out,
                                   capacity, (size_t)stride);
        job.phases = engine ? phases : NULL;
        ck_assert_int_eq(sw_pose_job_validate(&job), SW_OK);
        ck_assert_int_eq(sw_pose_job_run(&job), SW_OK);
        for (int i = 0; i < COUNT; i++) {
            if (!keep) last[i] = slopes[i];
            if (engine) {
                sw_character_update_slope(single[i], 1.0f / 60.0f, last[i]);
                sw_character_set_phase(single[i], phases[i]);
            } else {
                sw_character_update(single[i], 1.0f / 60.0f, last[i]);
            }
            if (update_only) continue;
            sw_character_pose(single[i], pose, (size_t)fx.C);
            ck_assert_msg(memcmp(pose, out + (size_t)i * stride, (size_t)C * sizeof *pose) == 0,
                          "frame %d character %d: the job differs from update + pose", f, i);
            for (int k = C; k < stride && i + 1 < COUNT; k++) ck_assert_float_eq(out[(size_t)i * stride + k], -12345.0f);
        }
    }
    for (int i = 0; i < COUNT; i++) {
        sw_character_state a, b;
        sw_character_get_state(job_chars[i], &a);
        sw_character_get_state(single[i], &b);
        ck_assert(memcmp(&a, &b, sizeof a) == 0);
    }
    free(out);
    free(pose);

    for (int i = 0; i < COUNT; i++) {
        sw_character_destroy(job_chars[i]);
        sw_character_destroy(single[i]);
    }
}
END_TEST

/* The job's validation: each bad field refused with its code, a rejected job changing nothing,
 * and the two jobs that are allowed with nothing to write. */
START_TEST(test_job_validation) {
    enum { COUNT = 16 };
    const int C = fx.C;
    sw_character *job_chars[COUNT];
    make_crowd(job_chars, COUNT);
    float slopes[COUNT] = {0};
    sw_character *other = make_character(fx.up, fx.up_walk, 0.0f, 0.0f);
    sw_character *mixed[2] = {job_chars[0], other}, *with_null[2] = {job_chars[0], NULL};
    float buf[2 * 80];
    sw_pose_job ok = make_job(job_chars, 2, slopes, 0.016f, buf, 2 * (size_t)C, (size_t)C);
    ck_assert_int_eq(sw_pose_job_validate(&ok), SW_OK);
    ok.size = (uint32_t)sizeof ok;
    ck_assert_int_eq(sw_pose_job_validate(&ok), SW_OK);
    sw_pose_job j;
    ck_assert_int_eq(sw_pose_job_validate(NULL), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_pose_job_run(NULL), SW_ERROR_INVALID_ARGUMENT);
    j = ok;
    j.size = (uint32_t)sizeof j + 8; /* a layout this library cannot know */
    ck_assert_int_eq(sw_pose_job_validate(&j), SW_ERROR_INVALID_ARGUMENT);
    j = ok;
    j.characters = NULL;
    ck_assert_int_eq(sw_pose_job_validate(&j), SW_ERROR_INVALID_ARGUMENT);
    j = ok;
    j.stride = (size_t)C - 1;
    ck_assert_int_eq(sw_pose_job_validate(&j), SW_ERROR_INVALID_ARGUMENT);
    j = ok;
    j.stride = 0;
    ck_assert_int_eq(sw_pose_job_validate(&j), SW_ERROR_INVALID_ARGUMENT);
    j = ok;
    j.characters = mixed;
    ck_assert_int_eq(sw_pose_job_validate(&j), SW_ERROR_INVALID_ARGUMENT);
    j = ok;
    j.characters = with_null;
    ck_assert_int_eq(sw_pose_job_validate(&j), SW_ERROR_INVALID_ARGUMENT);
    j = ok;
    j.dt = NAN;
    ck_assert_int_eq(sw_pose_job_validate(&j), SW_ERROR_INVALID_ARGUMENT);
    const float bad_phases[2] = {0.5f, INFINITY};
    j = ok;
    j.phases = bad_phases;
    ck_assert_int_eq(sw_pose_job_validate(&j), SW_ERROR_INVALID_ARGUMENT);
    /* Capacity: one float short of the last row, or a row count times stride past SIZE_MAX. */
    j = ok;
    j.out_capacity = 2 * (size_t)C - 1;
    ck_assert_int_eq(sw_pose_job_validate(&j), SW_ERROR_BUFFER_TOO_SMALL);
    j = ok;
    j.out_capacity = 0;
    ck_assert_int_eq(sw_pose_job_validate(&j), SW_ERROR_BUFFER_TOO_SMALL);
    j = ok;
    j.stride = SIZE_MAX - 10; /* stride + C wraps around */
    j.out_capacity = SIZE_MAX;
    ck_assert_int_eq(sw_pose_job_validate(&j), SW_ERROR_BUFFER_TOO_SMALL);
    /* A rejected job changes nothing. */
    sw_character_state before, after;
    sw_character_get_state(job_chars[0], &before);
    j = ok;
    j.characters = mixed;
    ck_assert_int_eq(sw_pose_job_run(&j), SW_ERROR_INVALID_ARGUMENT);
    j = ok;
    j.out_capacity = (size_t)C;
    ck_assert_int_eq(sw_pose_job_run(&j), SW_ERROR_BUFFER_TOO_SMALL);
    sw_character_get_state(job_chars[0], &after);
    ck_assert(memcmp(&before, &after, sizeof before) == 0);
    /* Allowed: nothing to do, or update only with no output array (stride and capacity then
     * unused). */
    j = make_job(NULL, 0, NULL, 0.016f, NULL, 0, 0);
    ck_assert_int_eq(sw_pose_job_run(&j), SW_OK);
    j = make_job(job_chars, COUNT, NULL, 0.016f, NULL, 0, 0);
    ck_assert_int_eq(sw_pose_job_run(&j), SW_OK);
    sw_character_destroy(other);
    for (int i = 0; i < COUNT; i++) sw_character_destroy(job_chars[i]);
}
END_TEST

/* ---------------------------------------------------------------------------------------
 * 10. Quaternion output
 * ------------------------------------------------------------------------------------- */

/* _i = 0: ordinary poses; _i = 1: an extrapolation so far (factor 100, slope 2000) that the
 * angles reach thousands of degrees, where the runtime's own sine and cosine must still agree
 * with libm's after reducing the angle. */
START_TEST(test_pose_quat) {
    const int C = fx.C, J = fx.J;
    float *pose = malloc((size_t)C * sizeof *pose);
    /* 16-byte aligned storage, used at offsets of 0 to 3 floats: the output must not need more
     * than float alignment (cglm's versor would crash at 4 of them). */
    float *storage = aligned_alloc(16, ((size_t)J * 4 + 4) * sizeof(float) + 16);
    const float slopes[] = {0.0f, 20.0f, -10.0f, 28.0f};
    double worst = 0.0;
    int checked = 0;
    for (int s = 0; s < 4; s++)
        for (int k = 0; k < 25; k++) {
            sw_character_desc cd = {0};
            cd.walk = fx.two_walk;
            cd.start_phase = (float)k / 25.0f;
            cd.start_slope = _i ? 2000.0f : slopes[s];
            cd.extrapolation = _i ? 100.0f : 0.0f;
            sw_character *ch = NULL;
            ck_assert_int_eq(sw_character_create(fx.two, &cd, &ch), SW_OK);
            sw_character_pose(ch, pose, (size_t)fx.C);
            float (*q)[4] = (float(*)[4])(void *)(storage + k % 4);
            float root[3] = {NAN, NAN, NAN};
            ck_assert_int_eq(sw_character_pose_quat(ch, q[0], 4 * (size_t)J, root), SW_OK);
            for (int j = 0; j < J; j++) {
                sw_model_joint joint;
                ck_assert_int_eq(sw_model_get_joint(fx.two, j, &joint), SW_OK);
                float xyz[3] = {0.0f, 0.0f, 0.0f};
                int axes[3], n = 0;
                for (int c = 0; c < joint.channel_count; c++) {
                    int type = joint.channels[c];
                    float v = pose[joint.first_channel + c];
                    if (type >= SW_CHANNEL_XROTATION) {
                        ck_assert_int_lt(n, 3);
                        axes[n++] = type - SW_CHANNEL_XROTATION;
                        xyz[type - SW_CHANNEL_XROTATION] = v;
                    } else if (j == 0) {
                        ck_assert_msg(root[type] == v, "root position %d: %g, the channel %g", type,
                                      (double)root[type], (double)v);
                    }
                }
                ck_assert_int_eq(n, 3);
                int order = -1;
                for (int o = 0; o < SW_ORDER_COUNT_; o++) {
                    int a[3];
                    sw_rotation_order_axes((sw_rotation_order)o, a);
                    if (a[0] == axes[0] && a[1] == axes[1] && a[2] == axes[2]) order = o;
                }
                ck_assert_int_ge(order, 0);
                float want[4];
                sw_euler_to_quat(xyz, (sw_rotation_order)order, want);
                for (int e = 0; e < 4; e++) worst = fmax(worst, fabs(q[j][e] - want[e]));
                checked++;
            }
            sw_character_destroy(ch);
        }
    /* The same product of half-angle quaternions; the runtime's polynomial sine and cosine are
     * within about 1e-7 of libm's, plus the reduction's rounding, which grows with the angle
     * (a few ulp of 1.57 per turn reduced): 1e-6 for walking angles, 2e-5 at thousands of
     * degrees. */
    ck_assert_msg(worst < (_i ? 2e-5 : 1e-6), "a joint's quaternion differs by %g", worst);
    ck_assert_int_eq(checked, 100 * J);
    free(pose);
    free(storage);
}
END_TEST

/* ---------------------------------------------------------------------------------------
 * 11. Bad descs
 * ------------------------------------------------------------------------------------- */

static void *only_alloc(size_t size, void *user) {
    (void)user;
    return malloc(size);
}

static void only_free(void *ptr, void *user) {
    (void)user;
    free(ptr);
}

enum {
    BAD_NULL_DESC, BAD_NULL_MODEL, BAD_NULL_OUT, BAD_BOTH, BAD_NEITHER, BAD_FRAMES_2, BAD_FRAMES_MANY,
    BAD_FRAMES_NEG, BAD_RATE_0, BAD_RATE_NAN, BAD_RATE_NEG, BAD_RATE_HUGE, BAD_CYCLE_NAN, BAD_CYCLE_INF,
    BAD_HALF_ALLOC, BAD_HALF_FREE, BAD_PHASE_1, BAD_PHASE_NEG, BAD_PHASE_NAN, BAD_EXTRAP_HALF, BAD_EXTRAP_NAN,
    BAD_EXTRAP_NEG, BAD_SMOOTH_NEG, BAD_SMOOTH_NAN, BAD_MARGIN_NEG, BAD_MARGIN_INF, BAD_START_SLOPE_NAN,
    BAD_SPEED_NEG, BAD_OTHER_WALK, BAD_SIZE, BAD_BIND_SIZE, BAD_LAYOUT_SIZE, BAD_CHANNELS_0, BAD_CHANNELS_FEWER,
    BAD_CHANNEL_TYPE, BAD_COUNT
};

START_TEST(test_bad_character_desc) {
    const int C = fx.C, N = fx.own.frames;
    size_t big = (size_t)(SW_WALK_MAX_FRAMES + 1) * C;
    float *cycle = calloc(big, sizeof *cycle);
    memcpy(cycle, fx.own.values, (size_t)N * C * sizeof *cycle);
    cycle_data data = {N, fx.own.rate, cycle};
    sw_walk_desc bind = bind_desc(&data);
    sw_layout layout = fx.layout;
    uint8_t types[SW_MODEL_MAX_CHANNELS];
    memcpy(types, fx.layout.channel_types, (size_t)C);
    layout.channel_types = types;
    bind.layout = &layout;
    sw_character_desc cd = {0};
    cd.bind = &bind;
    const sw_model *model = fx.up;
    sw_result want = SW_ERROR_INVALID_ARGUMENT;
    int null_desc = 0, null_out = 0;
    switch (_i) {
    case BAD_NULL_DESC: null_desc = 1; break;
    case BAD_NULL_MODEL: model = NULL; break;
    case BAD_NULL_OUT: null_out = 1; break;
    case BAD_BOTH: cd.walk = fx.up_walk; break;
    case BAD_NEITHER: cd.bind = NULL; break;
    case BAD_FRAMES_2: bind.frame_count = 2; break;
    case BAD_FRAMES_MANY: bind.frame_count = SW_WALK_MAX_FRAMES + 1; break;
    case BAD_FRAMES_NEG: bind.frame_count = -N; break;
    case BAD_RATE_0: bind.frame_rate = 0.0f; break;
    case BAD_RATE_NAN: bind.frame_rate = NAN; break;
    case BAD_RATE_NEG: bind.frame_rate = -120.0f; break;
    case BAD_RATE_HUGE: bind.frame_rate = 20000.0f; break;
    case BAD_CYCLE_NAN: cycle[(size_t)(N / 2) * C + 17] = NAN; want = SW_ERROR_NON_FINITE; break;
    case BAD_CYCLE_INF: cycle[(size_t)N * C - 1] = -INFINITY; want = SW_ERROR_NON_FINITE; break;
    case BAD_HALF_ALLOC: cd.allocator.alloc = only_alloc; break;
    case BAD_HALF_FREE: cd.allocator.free = only_free; break;
    case BAD_PHASE_1: cd.start_phase = 1.0f; break;
    case BAD_PHASE_NEG: cd.start_phase = -0.01f; break;
    case BAD_PHASE_NAN: cd.start_phase = NAN; break;
    case BAD_EXTRAP_HALF: cd.extrapolation = 0.5f; break;
    case BAD_EXTRAP_NAN: cd.extrapolation = NAN; break;
    case BAD_EXTRAP_NEG: cd.extrapolation = -2.0f; break;
    case BAD_SMOOTH_NEG: cd.smoothing_time = -0.1f; break;
    case BAD_SMOOTH_NAN: cd.smoothing_time = NAN; break;
    case BAD_MARGIN_NEG: cd.limit_margin = -0.5f; break; /* negative but not SW_LIMIT_MARGIN_NONE */
    case BAD_MARGIN_INF: cd.limit_margin = INFINITY; break;
    case BAD_START_SLOPE_NAN: cd.start_slope = NAN; break;
    case BAD_SPEED_NEG: bind.ground_speed = -1.0f; break;
    case BAD_OTHER_WALK: cd.bind = NULL; cd.walk = fx.two_walk; break; /* bound to the other model */
    case BAD_SIZE: cd.size = 3; break;
    case BAD_BIND_SIZE: bind.size = (uint32_t)sizeof bind + 16; break;
    case BAD_LAYOUT_SIZE: layout.size = 1; break;
    case BAD_CHANNELS_0: bind.channel_count = 0; bind.layout = NULL; want = SW_ERROR_LAYOUT_MISMATCH; break;
    case BAD_CHANNELS_FEWER: bind.channel_count = (size_t)C - 6; want = SW_ERROR_LAYOUT_MISMATCH; break;
    case BAD_CHANNEL_TYPE: types[7] = types[8]; want = SW_ERROR_LAYOUT_MISMATCH; break;
    default: ck_abort();
    }
    sw_character *ch = (sw_character *)cycle; /* a stale value the call must overwrite */
    sw_result r = sw_character_create(model, null_desc ? NULL : &cd, null_out ? NULL : &ch);
    ck_assert_msg(r == want, "case %d: %s, expected %s", _i, sw_result_string(r), sw_result_string(want));
    if (!null_out) ck_assert_ptr_null(ch);
    /* The same desc made valid again is accepted (the case, not the base, was wrong). */
    if (_i == BAD_OTHER_WALK) {
        ck_assert_int_eq(sw_character_create(fx.two, &cd, &ch), SW_OK);
        sw_character_destroy(ch);
    }
    free(cycle);
}
END_TEST

START_TEST(test_bad_walk_desc) {
    const int C = fx.C, N = fx.own.frames;
    float *cycle = malloc((size_t)N * C * sizeof *cycle);
    memcpy(cycle, fx.own.values, (size_t)N * C * sizeof *cycle);
    cycle_data data = {N, fx.own.rate, cycle};
    const sw_walk_desc good = bind_desc(&data);
    sw_walk *w = NULL;
    ck_assert_int_eq(sw_walk_create(fx.up, &good, &w), SW_OK);
    sw_walk_info wi;
    sw_walk_get_info(w, &wi);
    ck_assert_int_eq(wi.frame_count, N);
    ck_assert_double_eq_tol(wi.duration, (N - 1) / (double)(float)fx.own.rate, 1e-12);
    ck_assert(wi.dtw_cost >= 0.0 && isfinite(wi.dtw_cost));
    /* The time map pins the ends and increases strictly. */
    ck_assert_double_eq(wi.time_map[0], 0.0);
    ck_assert_double_eq(wi.time_map[fx.up_info.frame_count - 1], N - 1);
    for (int m = 1; m < fx.up_info.frame_count; m++) ck_assert(wi.time_map[m] > wi.time_map[m - 1]);
    sw_walk_destroy(w);
    sw_walk_destroy(NULL);

    sw_walk_desc d;
    ck_assert_int_eq(sw_walk_create(fx.up, &good, NULL), SW_ERROR_INVALID_ARGUMENT);
    w = (sw_walk *)cycle;
    ck_assert_int_eq(sw_walk_create(NULL, &good, &w), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_ptr_null(w);
    ck_assert_int_eq(sw_walk_create(fx.up, NULL, &w), SW_ERROR_INVALID_ARGUMENT);
    d = good;
    d.cycle = NULL;
    ck_assert_int_eq(sw_walk_create(fx.up, &d, &w), SW_ERROR_INVALID_ARGUMENT);
    d = good;
    d.frame_count = 2;
    ck_assert_int_eq(sw_walk_create(fx.up, &d, &w), SW_ERROR_INVALID_ARGUMENT);
    d = good;
    d.frame_rate = 0.0f;
    ck_assert_int_eq(sw_walk_create(fx.up, &d, &w), SW_ERROR_INVALID_ARGUMENT);
    d = good;
    d.ground_speed = NAN;
    ck_assert_int_eq(sw_walk_create(fx.up, &d, &w), SW_ERROR_INVALID_ARGUMENT);
    d = good;
    d.allocator.free = only_free;
    ck_assert_int_eq(sw_walk_create(fx.up, &d, &w), SW_ERROR_INVALID_ARGUMENT);
    cycle[5] = INFINITY;
    ck_assert_int_eq(sw_walk_create(fx.up, &good, &w), SW_ERROR_NON_FINITE);
    ck_assert_ptr_null(w);
    d = good;
    d.channel_count = (size_t)C + 1; /* more than the buffer holds: refused before a value is read */
    ck_assert_int_eq(sw_walk_create(fx.up, &d, &w), SW_ERROR_LAYOUT_MISMATCH);
    /* NULL is harmless everywhere after create, and refused. */
    float root[3];
    ck_assert_int_eq(sw_character_update(NULL, 0.1f, 1.0f), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_character_update_slope(NULL, 0.1f, 1.0f), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_character_set_phase(NULL, 0.5f), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_character_advance_phase(NULL, 0.5f), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_character_sync(NULL, NULL), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_character_pose(NULL, cycle, (size_t)fx.C), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_character_pose_quat(NULL, cycle, 4 * (size_t)fx.J, root), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_character_pose_additive(NULL, SW_ADDITIVE_PRE_MULTIPLY, cycle, 4 * (size_t)fx.J, root),
                     SW_ERROR_INVALID_ARGUMENT);
    sw_character_destroy(NULL);
    sw_character_state st;
    ck_assert_int_eq(sw_character_get_state(NULL, &st), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_float_eq(st.cycle_duration, 0.0f);
    ck_assert_int_eq(sw_walk_get_info(NULL, &wi), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_ptr_null(wi.time_map);
    free(cycle);
}
END_TEST

/* ---------------------------------------------------------------------------------------
 * 12. A person who is not in the set
 * ------------------------------------------------------------------------------------- */

/* RMS over the leg rotation channels (the fit's DTW weights) of a minus b over the cycle,
 * both sampled at the same phase, differences wrapped to [-180, 180). */
static double leg_rms(const float *a, const float *b, int count) {
    double sum = 0.0;
    for (int j = 0; j < count; j++)
        for (int k = 0; k < fx.leg_count; k++) {
            int c = fx.leg[k];
            double d = (double)a[(size_t)j * fx.C + c] - (double)b[(size_t)j * fx.C + c];
            d -= 360.0 * floor((d + 180.0) / 360.0);
            sum += d * d;
        }
    return sqrt(sum / ((double)count * fx.leg_count));
}

static void sample_cycle(const cycle_data *cycle, double phase, float *out) {
    const int C = fx.C, N = cycle->frames;
    double t = phase * (N - 1);
    int i = (int)floor(t);
    if (i > N - 2) i = N - 2;
    double f = t - i;
    for (int c = 0; c < C; c++) {
        double a = cycle->values[(size_t)i * C + c], b = cycle->values[(size_t)(i + 1) * C + c];
        out[c] = (float)(a + f * (b - a));
    }
}

/* RMS of (synthesised at slope, true at slope) and (level, true at slope) for a person's
 * cycles, over 200 phases. */
static void out_of_set(const sw_model *model, const cycle_data *level, const cycle_data *truth, float slope,
                       double *rms_synth, double *rms_level) {
    enum { SAMPLES = 200 };
    const int C = fx.C;
    float *synth = malloc((size_t)SAMPLES * C * sizeof *synth), *flat = malloc((size_t)SAMPLES * C * sizeof *flat);
    float *real = malloc((size_t)SAMPLES * C * sizeof *real);
    sw_walk_desc bind = bind_desc(level);
    sw_character_desc cd = {0};
    cd.bind = &bind;
    cd.start_slope = slope;
    sw_character *ch = NULL;
    ck_assert_int_eq(sw_character_create(model, &cd, &ch), SW_OK);
    sw_character_state st;
    sw_character_get_state(ch, &st);
    float dt = st.cycle_duration / SAMPLES;
    for (int j = 0; j < SAMPLES; j++) {
        sw_character_get_state(ch, &st);
        sw_character_pose(ch, synth + (size_t)j * C, (size_t)fx.C);
        sample_cycle(level, st.phase, flat + (size_t)j * C);
        sample_cycle(truth, st.phase, real + (size_t)j * C);
        sw_character_update(ch, dt, slope);
    }
    *rms_synth = leg_rms(synth, real, SAMPLES);
    *rms_level = leg_rms(flat, real, SAMPLES);
    sw_character_destroy(ch);
    free(synth);
    free(flat);
    free(real);
}

START_TEST(test_out_of_set_person) {
    ck_assert_int_gt(fx.leg_count, 10);
    double synth, level, synth_in, level_in;
    out_of_set(fx.up, &fx.extra_level, &fx.extra_true20, 20.0f, &synth, &level);
    /* For comparison, person 0 of the set. */
    cycle_data own20;
    make_cycle(0, 20.0, &own20);
    out_of_set(fx.up, &fx.own, &own20, 20.0f, &synth_in, &level_in);
    free(own20.values);
    fprintf(stderr,
            "character out-of-set person at 20 deg: leg RMS to the true walk %.2f deg (synthesised) vs %.2f "
            "(level); in-set person 0: %.2f vs %.2f\n",
            synth, level, synth_in, level_in);
    /* The method's claim (docs/method.md#4-the-difference-vector): the change works for people
     * outside the fitted set as it does inside. Two bounds:
     * - it removes at least 40 % of the slope's effect on the legs (synthesised within 0.6 of
     *   the level walk's distance to the truth), the bound check_eval holds every left-out
     *   person to; there the oracle (the others' mean change, perfectly aligned) leaves 0.35,
     *   what is individual in a response, and the rest is room for the alignment. Measured
     *   0.47 out of the set, 0.50 in it;
     * - out of the set it is at most 1.3 times the in-set person's error. If the residual were
     *   all individual response of spread sigma, an in-set person is expected sigma sqrt(1 - 1/6)
     *   from a mean of 6 people that holds them, a new person sigma sqrt(1 + 1/6): a ratio of
     *   sqrt(7/5) = 1.18, and 1.3 over that for one person's draw. Measured 1.02. */
    ck_assert_msg(synth <= 0.6 * level, "out of the set: synthesised %g, level %g (ratio %g > 0.6)", synth, level,
                  synth / level);
    ck_assert_msg(synth_in <= 0.6 * level_in, "in the set: synthesised %g, level %g (ratio %g > 0.6)", synth_in,
                  level_in, synth_in / level_in);
    ck_assert_msg(synth <= 1.3 * synth_in, "out of the set %g, in the set %g: ratio %g > 1.3", synth, synth_in,
                  synth / synth_in);
}
END_TEST

/* ---------------------------------------------------------------------------------------
 * 13. An engine drives the phase
 * ------------------------------------------------------------------------------------- */

START_TEST(test_set_and_advance_phase) {
    const int C = fx.C;
    float *a = malloc((size_t)C * sizeof *a), *b = malloc((size_t)C * sizeof *b);
    sw_character *ch = make_character(fx.up, fx.up_walk, 0.0f, 12.0f);
    /* set_phase is modulo 1; the pose is then the pose of a character started there, bit for bit */
    const struct {
        float set, want;
    } cases[] = {{0.25f, 0.25f}, {1.25f, 0.25f}, {-0.25f, 0.75f}, {1.0f, 0.0f}, {-3.0f, 0.0f}, {7.5f, 0.5f}};
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        ck_assert_int_eq(sw_character_set_phase(ch, cases[k].set), SW_OK);
        sw_character_state st;
        sw_character_get_state(ch, &st);
        ck_assert_msg(st.phase == cases[k].want, "set %g: phase %.9g, expected %g", (double)cases[k].set,
                      (double)st.phase, (double)cases[k].want);
        sw_character *fresh = make_character(fx.up, fx.up_walk, cases[k].want, 12.0f);
        sw_character_pose(ch, a, (size_t)C);
        sw_character_pose(fresh, b, (size_t)C);
        ck_assert(memcmp(a, b, (size_t)C * sizeof *a) == 0);
        sw_character_destroy(fresh);
    }
    /* a non-finite phase or delta is refused and changes nothing */
    sw_character_state before, after;
    sw_character_get_state(ch, &before);
    ck_assert_int_eq(sw_character_set_phase(ch, NAN), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_int_eq(sw_character_advance_phase(ch, INFINITY), SW_ERROR_INVALID_ARGUMENT);
    sw_character_get_state(ch, &after);
    ck_assert(memcmp(&before, &after, sizeof before) == 0);
    /* advance: ten tenths from 0.05 come back to 0.05 (double phase, float deltas: 1e-7) */
    sw_character_set_phase(ch, 0.05f);
    for (int i = 0; i < 10; i++) ck_assert_int_eq(sw_character_advance_phase(ch, 0.1f), SW_OK);
    sw_character_get_state(ch, &after);
    ck_assert_double_eq_tol(after.phase, 0.05, 1e-6);
    ck_assert_int_eq(sw_character_advance_phase(ch, -0.2f), SW_OK); /* backwards, wrapping */
    sw_character_get_state(ch, &after);
    ck_assert_double_eq_tol(after.phase, 0.85, 1e-6);
    sw_character_destroy(ch);
    free(a);
    free(b);
}
END_TEST

/* An engine playing its own level clip at the state's time_scale, and setting the phase from
 * its clip time, walks at the runtime's own cadence: after 600 frames of a changing, smoothed
 * slope its phase and pose match a character that advanced itself. update_slope moves the
 * filter exactly as update does and never the phase. */
START_TEST(test_engine_driven_playback) {
    const int C = fx.C;
    float *a = malloc((size_t)C * sizeof *a), *b = malloc((size_t)C * sizeof *b);
    sw_character_desc cd = {0};
    cd.walk = fx.up_walk;
    cd.smoothing_time = 0.3f;
    sw_character *self = NULL, *driven = NULL;
    ck_assert_int_eq(sw_character_create(fx.up, &cd, &self), SW_OK);
    ck_assert_int_eq(sw_character_create(fx.up, &cd, &driven), SW_OK);
    sw_walk_info wi;
    sw_walk_get_info(fx.up_walk, &wi);
    const float dt = 1.0f / 60.0f;
    double clip_time = 0.0, worst = 0.0; /* the engine's clip, T_own long, in double as engines keep time */
    for (int i = 0; i < 600; i++) {
        float slope = 10.0f + 12.0f * sinf(0.02f * (float)i);
        sw_character_state st;
        sw_character_get_state(driven, &st);
        float phase_before = st.phase;
        sw_character_update(self, dt, slope);
        ck_assert_int_eq(sw_character_update_slope(driven, dt, slope), SW_OK);
        sw_character_get_state(driven, &st);
        ck_assert_msg(st.phase == phase_before, "update_slope moved the phase");
        sw_character_state own;
        sw_character_get_state(self, &own);
        ck_assert_msg(own.slope == st.slope, "frame %d: filtered slope %g vs %g", i, (double)own.slope,
                      (double)st.slope);
        /* the engine advances its clip by dt x time_scale, the rate the new slope asks for */
        clip_time += (double)dt * (double)st.time_scale;
        ck_assert_int_eq(sw_character_set_phase(driven, (float)fmod(clip_time / wi.duration, 1.0)), SW_OK);
        sw_character_get_state(driven, &st);
        double d = fabs((double)st.phase - (double)own.phase);
        worst = fmax(worst, fmin(d, 1.0 - d));
    }
    /* time_scale is T_own / T(slope) rounded to float (relative 6e-8): over 600 frames of
     * about 1/66 cycle each that is 6e-7 of a cycle, and the set phase is a float (6e-8). */
    fprintf(stderr, "character engine-driven: phase within %.2g of the self-advancing character after 600 frames\n",
            worst);
    ck_assert_msg(worst < 2e-6, "the engine's phase drifts by %g", worst);
    /* sync: the follower takes the leader's phase; the same walk and slope pose alike */
    sw_character *follower = make_character(fx.up, fx.up_walk, 0.7f, 0.0f);
    sw_character_update(follower, dt, 10.0f + 12.0f * sinf(0.02f * 599.0f));
    for (int i = 0; i < 200; i++) sw_character_update_slope(follower, dt, 10.0f + 12.0f * sinf(0.02f * 599.0f));
    ck_assert_int_eq(sw_character_sync(follower, self), SW_OK);
    sw_character_state fs, ls;
    sw_character_get_state(follower, &fs);
    sw_character_get_state(self, &ls);
    ck_assert(fs.phase == ls.phase);
    sw_character_set_phase(self, 0.3f);
    sw_character_sync(follower, self);
    sw_character *twin = make_character(fx.up, fx.up_walk, 0.3f, 0.0f);
    sw_character_pose(follower, a, (size_t)C);
    sw_character_pose(twin, b, (size_t)C);
    ck_assert(memcmp(a, b, (size_t)C * sizeof *a) != 0); /* the slopes differ: not the same pose */
    sw_character_get_state(follower, &fs);
    ck_assert_double_eq_tol(fs.phase, 0.3, 1e-7);
    sw_character_destroy(twin);
    sw_character_destroy(follower);
    sw_character_destroy(self);
    sw_character_destroy(driven);
    free(a);
    free(b);
}
END_TEST

/* ---------------------------------------------------------------------------------------
 * 14. The additive output
 * ------------------------------------------------------------------------------------- */

static void quat_mul(const float *a, const float *b, double out[4]) {
    out[0] = (double)a[3] * b[0] + (double)a[0] * b[3] + (double)a[1] * b[2] - (double)a[2] * b[1];
    out[1] = (double)a[3] * b[1] - (double)a[0] * b[2] + (double)a[1] * b[3] + (double)a[2] * b[0];
    out[2] = (double)a[3] * b[2] + (double)a[0] * b[1] - (double)a[1] * b[0] + (double)a[2] * b[3];
    out[3] = (double)a[3] * b[3] - (double)a[0] * b[0] - (double)a[1] * b[1] - (double)a[2] * b[2];
}

/* Largest component difference of two rotations, the sign of a quaternion aside. */
static double rotation_diff(const double *a, const float *b) {
    double plus = 0.0, minus = 0.0;
    for (int e = 0; e < 4; e++) {
        plus = fmax(plus, fabs(a[e] - b[e]));
        minus = fmax(minus, fabs(a[e] + b[e]));
    }
    return fmin(plus, minus);
}

/* Base (+) additive = full: the level pose at the same phase (a second character at slope 0,
 * so nothing of the first one's inside is used) composed with the delta, as each mode says,
 * gives the full pose's rotations; base root + delta gives the full root. Over 40 phases, up-
 * and downhill, with limits on at an extrapolated slope. _i: 0 pre-, 1 post-multiplied. */
START_TEST(test_additive_composes_to_full) {
    const int J = fx.J;
    const size_t n = 4 * (size_t)J;
    float *full = malloc(n * sizeof *full), *base = malloc(n * sizeof *base), *delta = malloc(n * sizeof *delta);
    const struct {
        const sw_model *model;
        const sw_walk *walk;
        float slope;
        int limits;
    } runs[] = {{fx.up, fx.up_walk, 20.0f, 0}, {fx.two, fx.two_walk, -10.0f, 0}, {fx.up, fx.up_walk, 28.0f, 1}};
    const sw_additive_mode mode = _i ? SW_ADDITIVE_POST_MULTIPLY : SW_ADDITIVE_PRE_MULTIPLY;
    double worst = 0.0, worst_root = 0.0, largest_angle = 0.0;
    for (size_t r = 0; r < sizeof runs / sizeof runs[0]; r++)
        for (int k = 0; k < 40; k++) {
            sw_character_desc cd = {0};
            cd.walk = runs[r].walk;
            cd.start_phase = (float)k / 40.0f;
            cd.start_slope = runs[r].slope;
            cd.limits = runs[r].limits;
            sw_character *slope = NULL, *level = NULL;
            ck_assert_int_eq(sw_character_create(runs[r].model, &cd, &slope), SW_OK);
            cd.start_slope = 0.0f;
            cd.limits = 0;
            ck_assert_int_eq(sw_character_create(runs[r].model, &cd, &level), SW_OK);
            float root_full[3], root_base[3], root_delta[3];
            ck_assert_int_eq(sw_character_pose_quat(slope, full, n, root_full), SW_OK);
            ck_assert_int_eq(sw_character_pose_quat(level, base, n, root_base), SW_OK);
            ck_assert_int_eq(sw_character_pose_additive(slope, mode, delta, n, root_delta), SW_OK);
            for (int j = 0; j < J; j++) {
                const float *d = delta + 4 * j, *b = base + 4 * j;
                ck_assert(d[3] >= 0.0f); /* the short way round */
                double composed[4];
                if (mode == SW_ADDITIVE_PRE_MULTIPLY) quat_mul(d, b, composed);
                else quat_mul(b, d, composed);
                worst = fmax(worst, rotation_diff(composed, full + 4 * j));
                largest_angle = fmax(largest_angle, 2.0 * acos(fmin(1.0, (double)d[3])) * 180.0 / M_PI);
            }
            for (int e = 0; e < 3; e++)
                worst_root = fmax(worst_root, fabs((double)root_base[e] + root_delta[e] - root_full[e]));
            sw_character_destroy(slope);
            sw_character_destroy(level);
        }
    fprintf(stderr, "character additive (%s): base (+) delta within %.2g of the full rotations, root within %.2g; "
                    "largest delta %.1f deg\n",
            _i ? "post" : "pre", worst, worst_root, largest_angle);
    /* Each quaternion carries about 1e-7 from the polynomial sine and cosine and the three
     * products; the delta combines two of them and the composition a third: 1e-6 bounds it.
     * The root: one float subtraction and addition of values under 200 cm (ulp 1.5e-5). */
    ck_assert_msg(worst < 1e-6, "base (+) additive differs from the full pose by %g", worst);
    ck_assert_msg(worst_root < 5e-5, "the root's delta is off by %g", worst_root);
    ck_assert_msg(largest_angle > 2.0, "the deltas are only %g degrees: the test would not see a mistake",
                  largest_angle);
    /* At slope 0 the additive is the identity exactly, and the root delta zero. */
    sw_character *flat = make_character(fx.up, fx.up_walk, 0.4f, 0.0f);
    float root_delta[3];
    ck_assert_int_eq(sw_character_pose_additive(flat, mode, delta, n, root_delta), SW_OK);
    for (int j = 0; j < J; j++) {
        ck_assert(delta[4 * j] == 0.0f && delta[4 * j + 1] == 0.0f && delta[4 * j + 2] == 0.0f);
        ck_assert(delta[4 * j + 3] == 1.0f);
    }
    for (int e = 0; e < 3; e++) ck_assert(root_delta[e] == 0.0f);
    sw_character_destroy(flat);
    free(full);
    free(base);
    free(delta);
}
END_TEST

Suite *sw_character_suite(void) {
    Suite *s = suite_create("character");
    TCase *tc = tcase_create("runtime");
    tcase_add_unchecked_fixture(tc, fixture_setup, fixture_teardown);
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, test_level_is_own_walk);
    tcase_add_test(tc, test_cycle_closed_at_seam);
    tcase_add_test(tc, test_cycle_near_the_cap_closes_finite);
    tcase_add_test(tc, test_seamless_at_every_slope);
    tcase_add_test(tc, test_agrees_with_method);
    tcase_add_test(tc, test_whole_turns_bind_alike);
    tcase_add_test(tc, test_cycle_duration);
    tcase_add_test(tc, test_phase_continuity);
    tcase_add_test(tc, test_slope_ramp_no_pop);
    tcase_add_test(tc, test_smoothing_step);
    tcase_add_test(tc, test_policy_invalid_slope_keeps_last);
    tcase_add_test(tc, test_policy_bad_dt_does_not_advance);
    tcase_add_test(tc, test_state_phase_below_one);
    tcase_add_test(tc, test_policy_clamp_and_extrapolation);
    tcase_add_test(tc, test_policy_downhill);
    tcase_add_test(tc, test_policy_extreme_inputs_finite);
    tcase_add_test(tc, test_limits);
    tcase_add_test(tc, test_limits_leave_in_range);
    tcase_add_test(tc, test_limits_keep_own_range);
    tcase_add_test(tc, test_no_allocation_per_frame);
    tcase_add_test(tc, test_create_out_of_memory);
    tcase_add_test(tc, test_threads_bit_identical);
    tcase_add_test(tc, test_job_equals_single_calls);
    tcase_add_test(tc, test_job_validation);
    tcase_add_loop_test(tc, test_pose_quat, 0, 2);
    tcase_add_loop_test(tc, test_bad_character_desc, 0, BAD_COUNT);
    tcase_add_test(tc, test_bad_walk_desc);
    tcase_add_test(tc, test_out_of_set_person);
    tcase_add_test(tc, test_set_and_advance_phase);
    tcase_add_test(tc, test_engine_driven_playback);
    tcase_add_loop_test(tc, test_additive_composes_to_full, 0, 2);
    suite_add_tcase(s, tc);
    return s;
}
