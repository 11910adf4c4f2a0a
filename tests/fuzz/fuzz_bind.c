/*
 * libFuzzer target: the bind path. A level cycle made from the input (a real prepared cycle
 * of the generator's walk, cut to 3..N frames, with values replaced by NaN, infinities, 1e30,
 * denormals or garbage, a fuzzed frame rate, ground speed and channel count, the layout given,
 * withheld or wrong) goes into sw_walk_create and sw_character_create with fuzzed options;
 * what binds then plays 300 frames of update and pose on fuzzed slopes and time steps.
 * Checked, beyond memory safety (abort is a finding):
 * - a refusal is one of the documented codes, and a cycle holding a non-finite value is never
 *   bound;
 * - the allocations are the sizes sw_walk_memory_size and sw_character_memory_size promise;
 * - every pose channel, quaternion and additive output is finite, the phase stays in [0, 1)
 *   and the state is finite, whatever the slopes and time steps.
 * The model is fitted once, in process, from a small generated set with both sides.
 */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fuzz_input.h"
#include "slopewalk/slopewalk_offline.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define FAIL(...)                              \
    do {                                       \
        fprintf(stderr, "bind: " __VA_ARGS__); \
        fputc('\n', stderr);                   \
        abort();                               \
    } while (0)

static struct {
    sw_model *model;
    sw_level_cycle cycle;
    size_t C, J;
} fx;

static void remove_set(const char *dir, const sw_manifest *m) {
    char path[4200];
    for (int i = 0; i < m->row_count; i++) unlink(m->rows[i].path);
    snprintf(path, sizeof path, "%s/manifest.tsv", dir);
    unlink(path);
    rmdir(dir);
}

static void setup(void) {
    static const double slopes[] = {-10.0, 0.0, 10.0, 20.0};
    sw_gen_desc gen = {0};
    gen.people = 3;
    gen.slope_count = 4;
    gen.slopes_deg = slopes;
    gen.duration_s = 4.0;
    char dir[] = "/tmp/sw_fuzz_bind_XXXXXX", manifest[64];
    sw_error err;
    sw_fit fit;
    if (!mkdtemp(dir) || sw_gen_write_set(&gen, dir, NULL, &err) != SW_OK) FAIL("cannot generate the set");
    snprintf(manifest, sizeof manifest, "%s/manifest.tsv", dir);
    if (sw_fit_run(manifest, NULL, &fit, &err) != SW_OK) FAIL("cannot fit: %s", err.message);
    remove_set(dir, &fit.manifest);
    sw_model_data d;
    sw_fit_model_data(&fit, &d);
    if (sw_model_from_data(&d, NULL, &fx.model, &err) != SW_OK) FAIL("cannot load the model");
    sw_fit_free(&fit);
    sw_bvh bvh;
    if (sw_gen_walk(&gen, 0, 0.0, &bvh, NULL) != SW_OK ||
        sw_level_cycle_from_bvh(&bvh, NULL, 1.0, &fx.cycle, &err) != SW_OK)
        FAIL("cannot make the level cycle");
    sw_bvh_free(&bvh);
    sw_model_info info;
    sw_model_get_info(fx.model, &info);
    fx.C = (size_t)info.channel_count;
    fx.J = (size_t)info.joint_count;
}

static float odd_float(bytes_in *in, float ordinary) {
    static const float odd[] = {NAN, INFINITY, -INFINITY, 1e30f, -1e30f, FLT_MAX, -FLT_MAX, 1e-40f, -1e-42f, -0.0f,
                                0.0f, 1.0f, -1.0f, 10.0f, 1e-30f, 10000.0f, 10000.5f};
    int b = take(in, -1);
    if (b < 0 || b < 160) return ordinary;
    if (b < 160 + (int)(sizeof odd / sizeof odd[0])) return odd[b - 160];
    uint32_t u = 0;
    for (int i = 0; i < 4; i++) u = u << 8 | (uint32_t)take(in, 0);
    float f;
    memcpy(&f, &u, sizeof f);
    return f;
}

/* Counts what the runtime asks for, to compare with its memory_size promises. */
typedef struct ledger {
    size_t sizes[8];
    int count;
} ledger;
static void *ledger_alloc(size_t size, void *user) {
    ledger *l = user;
    if (l->count < 8) l->sizes[l->count] = size;
    l->count++;
    return malloc(size);
}
static void ledger_free(void *p, void *user) {
    (void)user;
    free(p);
}

static int finite_all(const float *v, size_t n) {
    for (size_t i = 0; i < n; i++)
        if (!isfinite(v[i])) return 0;
    return 1;
}

static void play(sw_character *ch, const bytes_in *in) {
    float *pose = malloc(fx.C * sizeof *pose), *q = malloc(4 * fx.J * sizeof *q), root[3];
    for (int f = 0; f < 300; f++) {
        /* the rest of the input, round and round, as slopes and time steps */
        uint8_t window[12];
        for (size_t k = 0; k < sizeof window; k++) window[k] = in->n ? in->p[((size_t)f * 5 + k) % in->n] : 0;
        bytes_in step = {window, in->n ? sizeof window : 0};
        float slope = odd_float(&step, (float)((f * 7) % 61 - 25));
        float dt = odd_float(&step, 1.0f / 60.0f);
        if (sw_character_update(ch, dt, slope) != SW_OK) FAIL("update refused a valid character");
        if (sw_character_pose(ch, pose, fx.C) != SW_OK || !finite_all(pose, fx.C)) FAIL("pose not finite at frame %d", f);
        sw_character_state st;
        sw_character_get_state(ch, &st);
        if (!(st.phase >= 0.0f && st.phase < 1.0f) || !isfinite(st.slope) || !(st.cycle_duration > 0.0f) ||
            !isfinite(st.cycle_duration) || !isfinite(st.time_scale) || !isfinite(st.root_speed))
            FAIL("state out of range at frame %d: phase %g, slope %g, cycle %g s, time scale %g, root speed %g", f,
                 (double)st.phase, (double)st.slope, (double)st.cycle_duration, (double)st.time_scale,
                 (double)st.root_speed);
        if (f % 50 == 0) {
            if (sw_character_pose_quat(ch, q, 4 * fx.J, root) != SW_OK || !finite_all(q, 4 * fx.J) || !finite_all(root, 3))
                FAIL("quaternion pose not finite");
            if (sw_character_pose_additive(ch, (sw_additive_mode)(f / 50 % 2), q, 4 * fx.J, root) != SW_OK ||
                !finite_all(q, 4 * fx.J) || !finite_all(root, 3))
                FAIL("additive pose not finite");
        }
    }
    free(pose);
    free(q);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    if (!fx.model) setup();
    bytes_in in = {data, size};
    const sw_level_cycle *base = &fx.cycle;
    /* the cycle: the first N frames of the real one, some values replaced */
    int N = 3 + take(&in, base->frame_count - 3) % (base->frame_count - 2);
    float *cycle = malloc((size_t)N * fx.C * sizeof *cycle);
    memcpy(cycle, base->values, (size_t)N * fx.C * sizeof *cycle);
    int edits = take(&in, 0) % 8, non_finite = 0;
    for (int e = 0; e < edits; e++) {
        size_t at = ((size_t)take(&in, 0) << 8 | (size_t)take(&in, 0)) % ((size_t)N * fx.C);
        cycle[at] = odd_float(&in, cycle[at] + 90.0f);
    }
    for (size_t i = 0; i < (size_t)N * fx.C; i++) non_finite |= !isfinite(cycle[i]);
    sw_walk_desc wd = sw_level_cycle_walk_desc(base);
    wd.cycle = cycle;
    wd.frame_count = N;
    wd.frame_rate = odd_float(&in, (float)base->frame_rate);
    wd.ground_speed = odd_float(&in, 100.0f);
    int shape = take(&in, 0) % 16;
    if (shape == 13) wd.layout = NULL;
    if (shape == 14) wd.channel_count = fx.C - 1;
    sw_layout wrong;
    if (shape == 15) {
        wrong = *wd.layout;
        wrong.joint_count = wrong.joint_count - 1;
        wd.layout = &wrong;
    }
    ledger walk_ledger = {{0}, 0};
    wd.allocator = (sw_allocator){ledger_alloc, ledger_free, &walk_ledger};

    sw_walk *walk = NULL;
    sw_result r = sw_walk_create(fx.model, &wd, &walk);
    if (r == SW_OK) {
        size_t bytes = 0, scratch = 0;
        if (sw_walk_memory_size(fx.model, N, &bytes, &scratch) != SW_OK || walk_ledger.count != 2 ||
            walk_ledger.sizes[0] + walk_ledger.sizes[1] != bytes + scratch)
            FAIL("the walk's allocations (%d: %zu, %zu) are not what sw_walk_memory_size says (%zu, %zu)", walk_ledger.count,
                 walk_ledger.sizes[0], walk_ledger.sizes[1], bytes, scratch);
        if (non_finite) FAIL("a cycle with a non-finite value was bound");
    } else if (r != SW_ERROR_INVALID_ARGUMENT && r != SW_ERROR_LAYOUT_MISMATCH && r != SW_ERROR_NON_FINITE && r != SW_ERROR_LIMIT_EXCEEDED) {
        FAIL("sw_walk_create: an undocumented %s", sw_result_string(r));
    }

    /* a character over the walk, or binding the cycle itself, with fuzzed options */
    sw_character_desc cd = {0};
    int own = take(&in, 0) % 4 == 0 || !walk;
    if (own) cd.bind = &wd;
    else cd.walk = walk;
    cd.smoothing_time = odd_float(&in, 0.2f);
    cd.extrapolation = odd_float(&in, 0.0f);
    cd.limits = take(&in, 0) % 2;
    cd.limit_margin = odd_float(&in, 0.0f);
    cd.start_phase = odd_float(&in, 0.25f);
    cd.start_slope = odd_float(&in, 5.0f);
    ledger ch_ledger = {{0}, 0};
    cd.allocator = (sw_allocator){ledger_alloc, ledger_free, &ch_ledger};
    sw_character *ch = NULL;
    r = sw_character_create(fx.model, &cd, &ch);
    if (r == SW_OK) {
        size_t bytes = 0, scratch = 0;
        if (sw_character_memory_size(fx.model, &cd, &bytes, &scratch) != SW_OK ||
            ch_ledger.count != (scratch ? 2 : 1) || ch_ledger.sizes[0] + (scratch ? ch_ledger.sizes[1] : 0) != bytes + scratch)
            FAIL("the character's allocations are not what sw_character_memory_size says");
        play(ch, &in);
        sw_character_destroy(ch);
    } else if (r != SW_ERROR_INVALID_ARGUMENT && r != SW_ERROR_LAYOUT_MISMATCH && r != SW_ERROR_NON_FINITE && r != SW_ERROR_LIMIT_EXCEEDED) {
        FAIL("sw_character_create: an undocumented %s", sw_result_string(r));
    }
    sw_walk_destroy(walk);
    free(cycle);
    return 0;
}
