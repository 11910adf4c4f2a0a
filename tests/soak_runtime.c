/*
 * soak_runtime: the runtime under hostile input for a long time (docs/reliability.md, "Soak").
 *
 *     soak_runtime [CHARACTERS [FRAMES]]      default 10000 characters x 100000 frames
 *
 * It fits a small generated set with an uphill and a downhill side, binds one level cycle
 * that most characters share (every 100th binds its own), and plays every character for
 * FRAMES frames, each on a stream of slopes and time steps chosen by its index:
 *   constant slopes (inside the data, beyond it, downhill, level) at dt 1/60 or 1/144;
 *   NaN, +-Inf, +-1e30, FLT_MAX, denormals and -0 as slopes; sudden steps of 40 degrees;
 *   dt of 0, negative, 10 s, denormal, NaN, +-Inf and 1e30; smoothing and limits on and off.
 * After every update it checks that every channel of the pose is finite, the phase is in
 * [0, 1) and the state is finite; every 64th frame the quaternion and additive outputs too.
 * For the constant streams it checks that the cycle period does not drift: after FRAMES frames
 * the phase equals start + FRAMES dt / T(slope), computed here from the model's and the walk's
 * own numbers, to 1e-6 cycles (the state's phase is a float: 6e-8 at best; a phase summed in
 * float would be off by about 1e-3 after 100,000 frames), and it wrapped as many times. It counts allocations
 * during the loop (the desc allocators and, through the linker's --wrap, every malloc,
 * calloc, realloc and free the process makes): there must be none.
 * It prints the counts and exits 1 when any is not clean. CTest runs a short version
 * (soak_runtime_short); the full one is a program to run by hand (about 2 minutes).
 */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "test_util.h"

/* ---- counting every allocation --------------------------------------------------------- */

static uint64_t allocations; /* the desc allocators' calls and every malloc-family call */

void *__real_malloc(size_t size);
void *__real_calloc(size_t n, size_t size);
void *__real_realloc(void *p, size_t size);
void __real_free(void *p);
void *__wrap_malloc(size_t size);
void *__wrap_calloc(size_t n, size_t size);
void *__wrap_realloc(void *p, size_t size);
void __wrap_free(void *p);
void *__wrap_malloc(size_t size) {
    allocations++;
    return __real_malloc(size);
}
void *__wrap_calloc(size_t n, size_t size) {
    allocations++;
    return __real_calloc(n, size);
}
void *__wrap_realloc(void *p, size_t size) {
    allocations++;
    return __real_realloc(p, size);
}
void __wrap_free(void *p) {
    if (p) allocations++;
    __real_free(p);
}

static void *count_alloc(size_t size, void *user) {
    (void)user;
    allocations++;
    return __real_malloc(size);
}
static void count_free(void *p, void *user) {
    (void)user;
    allocations++;
    __real_free(p);
}
static const sw_allocator counting = {count_alloc, count_free, NULL};

/* ---- the streams ------------------------------------------------------------------------- */

enum {
    CONSTANT_60,   /* constant slope, dt 1/60: the drift check */
    CONSTANT_144,  /* constant slope, dt 1/144: the drift check */
    NON_FINITE,    /* NaN, +-Inf slopes among ordinary ones, dt 1/60 */
    HUGE_SLOPES,   /* +-1e30, FLT_MAX, denormals, -0 */
    STEPS,         /* sudden 40-degree steps, jittered dt */
    BAD_DT,        /* dt 0, negative, 10 s, denormal, NaN, Inf, 1e30, at a constant slope */
    EVERYTHING,    /* any slope and any dt, every frame */
    KIND_COUNT
};
static const char *const kind_names[KIND_COUNT] = {"constant slope, dt 1/60", "constant slope, dt 1/144",
                                                   "NaN and infinite slopes", "huge and denormal slopes",
                                                   "40-degree steps", "bad time steps", "anything, every frame"};

static const float constant_slopes[] = {0.0f, 5.0f, 12.5f, 20.0f, 27.5f, -4.0f, -10.0f, -14.0f};
#define CONSTANT_SLOPES (sizeof constant_slopes / sizeof constant_slopes[0])

static uint64_t next(uint64_t *s) {
    *s ^= *s << 13;
    *s ^= *s >> 7;
    *s ^= *s << 17;
    return *s;
}

static float odd_slope(uint64_t r) {
    static const float odd[] = {NAN, INFINITY, -INFINITY, 1e30f, -1e30f, FLT_MAX, -FLT_MAX, 1e-40f, -1e-42f, -0.0f, 0.0f};
    return odd[r % (sizeof odd / sizeof odd[0])];
}
static float odd_dt(uint64_t r) {
    static const float odd[] = {0.0f, -0.016f, -10.0f, 10.0f, 1e-40f, NAN, INFINITY, -INFINITY, 1e30f, 1.0f / 60.0f};
    return odd[r % (sizeof odd / sizeof odd[0])];
}

typedef struct player {
    sw_character *ch;
    int kind;
    float slope, dt;      /* the constant stream's */
    double start_phase;
    uint64_t rng;
    float last_phase;
    long wraps;
} player;

static void frame_input(player *p, long frame, float *slope, float *dt) {
    uint64_t r = next(&p->rng);
    switch (p->kind) {
    case CONSTANT_60:
    case CONSTANT_144: *slope = p->slope; *dt = p->dt; break;
    case NON_FINITE: *slope = r % 3 == 0 ? odd_slope(r >> 8) : (float)((int)(r >> 40) % 50 - 20); *dt = 1.0f / 60.0f; break;
    case HUGE_SLOPES: *slope = odd_slope(r >> 8); *dt = 1.0f / 60.0f; break;
    case STEPS: *slope = (frame / 37) % 2 ? 25.0f : -15.0f; *dt = (float)((r >> 40) % 1000) * 5e-5f; break;
    case BAD_DT: *slope = 10.0f; *dt = r % 4 == 0 ? odd_dt(r >> 8) : 1.0f / 60.0f; break;
    default: *slope = r % 2 ? odd_slope(r >> 8) : (float)((int)(r >> 40) % 200 - 100); *dt = odd_dt(r >> 20); break;
    }
}

/* ---- the checks ---------------------------------------------------------------------------- */

typedef struct counts {
    uint64_t frames, values, non_finite, phase_out, state_bad, errors, quat_checks;
    uint64_t drift_checked, drift_failed, wraps_failed;
    double drift_max;
} counts;

static int finite_all(const float *v, size_t n) {
    int ok = 1;
    for (size_t i = 0; i < n; i++) ok &= isfinite(v[i]) != 0;
    return ok;
}

/* T(slope) from the model's cycle line and the walk's own duration: what the runtime's header
 * promises, computed here independently. */
static double expected_period(const sw_model *model, const sw_walk *walk, float slope) {
    sw_walk_info wi;
    sw_walk_get_info(walk, &wi);
    sw_model_side side;
    if (slope == 0.0f || sw_model_get_side(model, slope < 0.0f ? 1 : 0, &side) != SW_OK) return wi.duration;
    double ratio = (side.cycle_intercept + side.cycle_slope * (double)slope) / side.cycle_intercept;
    return wi.duration * ratio;
}

/* Character i of the soak: its stream kind, its binding (one in 100 binds its own cycle) and
 * the options that stream exercises. Returns 0 when the runtime refuses it. */
static int player_make(player *p, long i, const sw_model *model, sw_walk *walk, const sw_walk_desc *wd) {
    p->kind = (int)(i % KIND_COUNT);
    p->rng = 0x9E3779B97F4A7C15ull * (uint64_t)(i + 1);
    p->slope = constant_slopes[(i / KIND_COUNT) % CONSTANT_SLOPES];
    p->dt = p->kind == CONSTANT_144 ? 1.0f / 144.0f : 1.0f / 60.0f;
    sw_character_desc cd = {0};
    int constant = p->kind == CONSTANT_60 || p->kind == CONSTANT_144;
    sw_walk_desc own = *wd;
    if (i % 100 == 99) cd.bind = &own; /* its own binding */
    else cd.walk = walk;
    cd.smoothing_time = constant ? 0.0f : (i / KIND_COUNT) % 3 == 0 ? 0.0f : (i / KIND_COUNT) % 3 == 1 ? 0.2f : 5.0f;
    cd.limits = (i / 3) % 2;
    cd.extrapolation = (i / 5) % 3 == 0 ? 0.0f : (i / 5) % 3 == 1 ? 1.0f : 3.0f;
    if (constant) cd.extrapolation = 0.0f; /* 27.5 is then within 1.5 x 20 */
    cd.start_phase = (float)((i * 7919) % 1000) / 1000.0f;
    cd.start_slope = constant ? p->slope : 0.0f;
    cd.allocator = counting;
    sw_result r = sw_character_create(model, &cd, &p->ch);
    if (r != SW_OK) {
        fprintf(stderr, "soak_runtime: sw_character_create %ld: %s\n", i, sw_result_string(r));
        return 0;
    }
    p->start_phase = cd.start_phase;
    p->last_phase = cd.start_phase;
    return 1;
}

/* One frame of one character: update, every output checked; the quaternion and additive
 * outputs when `extra`. pose and quat hold C and 4 J floats. */
static void player_frame(player *p, long f, int extra, float *pose, size_t C, float *quat, size_t J, counts *n) {
    float slope, dt;
    frame_input(p, f, &slope, &dt);
    if (sw_character_update(p->ch, dt, slope) != SW_OK) n->errors++;
    if (sw_character_pose(p->ch, pose, C) != SW_OK) n->errors++;
    n->non_finite += !finite_all(pose, C);
    n->values += C;
    sw_character_state st;
    sw_character_get_state(p->ch, &st);
    n->phase_out += !(st.phase >= 0.0f && st.phase < 1.0f);
    n->state_bad += !(isfinite(st.slope) && isfinite(st.cycle_duration) && st.cycle_duration > 0.0f &&
                      isfinite(st.time_scale) && st.time_scale > 0.0f && isfinite(st.root_speed));
    p->wraps += st.phase < p->last_phase;
    p->last_phase = st.phase;
    if (extra) {
        float root[3];
        if (sw_character_pose_quat(p->ch, quat, 4 * J, root) != SW_OK) n->errors++;
        n->non_finite += !finite_all(quat, 4 * J) + !finite_all(root, 3);
        if (sw_character_pose_additive(p->ch, SW_ADDITIVE_PRE_MULTIPLY, quat, 4 * J, root) != SW_OK) n->errors++;
        n->non_finite += !finite_all(quat, 4 * J) + !finite_all(root, 3);
        n->quat_checks += 2;
    }
}

/* The drift check of a constant stream after `frames` frames: its phase against the one the
 * cycle line predicts. */
static void player_check_drift(const player *p, const sw_model *model, const sw_walk *walk, long frames, counts *n) {
    sw_character_state st;
    sw_character_get_state(p->ch, &st);
    double period = expected_period(model, walk, p->slope);
    double cycles = p->start_phase + (double)frames * (double)p->dt / period;
    double want = cycles - floor(cycles);
    double error = fabs((double)st.phase - want);
    if (error > 0.5) error = 1.0 - error; /* across the wrap */
    n->drift_checked++;
    if (error > n->drift_max) n->drift_max = error;
    /* the float state.phase carries 6e-8; the double phase inside, ~1e-11 after 1e5 frames */
    n->drift_failed += error > 1e-6;
    n->wraps_failed += p->wraps != (long)floor(cycles) && fabs(cycles - floor(cycles + 0.5)) > 1e-6;
}

/* The soak's figures; returns 1 when every check is clean. */
static int print_counts(const counts *n, double seconds, uint64_t loop_allocations) {
    printf("character-frames:            %llu (%.1f s, %.0f ns each)\n", (unsigned long long)n->frames, seconds,
           1e9 * seconds / (double)n->frames);
    printf("channel values checked:      %llu, not finite: %llu\n", (unsigned long long)n->values,
           (unsigned long long)n->non_finite);
    printf("quaternion/additive poses:   %llu checked\n", (unsigned long long)n->quat_checks);
    printf("phase outside [0, 1):        %llu\n", (unsigned long long)n->phase_out);
    printf("state not finite or <= 0:    %llu\n", (unsigned long long)n->state_bad);
    printf("calls that returned errors:  %llu\n", (unsigned long long)n->errors);
    printf("drift, constant streams:     %llu checked, largest phase error %.2e cycles, %llu over 1e-6, "
           "%llu wrap counts off\n", (unsigned long long)n->drift_checked, n->drift_max,
           (unsigned long long)n->drift_failed, (unsigned long long)n->wraps_failed);
    printf("allocations during the loop: %llu\n", (unsigned long long)loop_allocations);
    int clean = n->non_finite == 0 && n->phase_out == 0 && n->state_bad == 0 && n->errors == 0 &&
                n->drift_failed == 0 && n->wraps_failed == 0 && loop_allocations == 0 && n->drift_checked > 0;
    printf("%s\n", clean ? "clean" : "NOT CLEAN");
    return clean;
}

int main(int argc, char **argv) {
    long count = argc > 1 ? atol(argv[1]) : 10000, frames = argc > 2 ? atol(argv[2]) : 100000;
    if (count < KIND_COUNT || frames < 1) {
        fprintf(stderr, "usage: soak_runtime [CHARACTERS >= %d [FRAMES >= 1]]\n", KIND_COUNT);
        return 2;
    }
    /* A model with both sides. */
    sw_gen_desc gen = sw_test_two_sided_set();
    sw_model *model;
    sw_test_fit_model(&gen, NULL, &model);
    sw_level_cycle cycle;
    sw_test_level_cycle(&gen, 0, 0.0, &cycle);
    sw_model_info info;
    sw_model_get_info(model, &info);
    const size_t C = (size_t)info.channel_count, J = (size_t)info.joint_count;
    sw_walk_desc wd = sw_level_cycle_walk_desc(&cycle);
    wd.allocator = counting;
    sw_walk *walk;
    sw_result r = sw_walk_create(model, &wd, &walk);
    if (r != SW_OK) {
        fprintf(stderr, "soak_runtime: sw_walk_create: %s\n", sw_result_string(r));
        return 1;
    }

    player *players = calloc((size_t)count, sizeof *players);
    float *pose = malloc(C * sizeof *pose), *quat = malloc(4 * J * sizeof *quat);
    if (!players || !pose || !quat) return 1;
    for (long i = 0; i < count; i++)
        if (!player_make(&players[i], i, model, walk, &wd)) return 1;
    printf("soak: %ld characters x %ld frames, %zu channels, %zu joints; %d stream kinds:\n", count, frames, C, J, KIND_COUNT);
    for (int k = 0; k < KIND_COUNT; k++) printf("  %d: %s\n", k, kind_names[k]);
    fflush(stdout); /* stdout's buffer exists from here on: nothing allocates in the loop */

    counts n;
    memset(&n, 0, sizeof n);
    uint64_t allocations_before = allocations;
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    for (long f = 0; f < frames; f++) {
        for (long i = 0; i < count; i++) player_frame(&players[i], f, f % 64 == 0, pose, C, quat, J, &n);
        n.frames += (uint64_t)count;
    }
    clock_gettime(CLOCK_MONOTONIC, &t1);
    uint64_t loop_allocations = allocations - allocations_before;
    for (long i = 0; i < count; i++)
        if (players[i].kind == CONSTANT_60 || players[i].kind == CONSTANT_144)
            player_check_drift(&players[i], model, walk, frames, &n);
    double seconds = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
    int clean = print_counts(&n, seconds, loop_allocations);

    for (long i = 0; i < count; i++) sw_character_destroy(players[i].ch);
    free(players);
    free(pose);
    free(quat);
    sw_walk_destroy(walk);
    sw_level_cycle_free(&cycle);
    sw_model_destroy(model);
    return clean ? 0 : 1;
}
