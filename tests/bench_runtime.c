/* bench_runtime: what the runtime costs per character and frame.
 *
 *     bench_runtime [MODEL.swm]
 *
 * Without an argument it generates the default set (6 people x 0, 5, 10, 15, 20 degrees x
 * 20 s), fits it in process and loads the model from memory; with one it loads that model
 * (which must be on the generator's standard character). It binds person 0's level cycle and
 * measures, best of several repetitions (CLOCK_MONOTONIC):
 * - ns per character-frame of sw_character_update + sw_character_pose (channels), of
 *   update + sw_character_pose_quat and of update + sw_character_pose_additive, for 1, 100 and
 *   10,000 characters sharing one walk, for 100 characters each binding its own walk, and
 *   through sw_pose_job_run;
 * - the same work done the straightforward way (below), in the same run, as a ratio;
 * - the time to bind a cycle (sw_walk_create) and the memory per character and per walk
 *   (the blocks' sizes, counted by the desc's allocator).
 * - the foot IK's cost per character-frame on top of update + sw_character_pose_quat (both feet
 *   on a plane of the slope, the character moved by its root motion), and the contact query's
 *   (sw_character_contacts), for 100 characters sharing one walk bound with its feet.
 * It prints whether the runtime's targets hold: <= 150 ns per character-frame with channel
 * output (66 channels), >= 3x faster than straightforward, and the foot IK <= 100 ns on top of
 * the pose. A checksum of every output is printed so nothing is optimised away. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include <dirent.h>

#include "slopewalk/slopewalk_offline.h"

static double now_s(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void fail(const char *what, sw_result r, const sw_error *err) {
    fprintf(stderr, "bench_runtime: %s: %s%s%s\n", what, sw_result_string(r), err ? ": " : "", err ? err->message : "");
    exit(EXIT_FAILURE);
}

static void remove_dir(const char *dir) {
    DIR *d = opendir(dir);
    if (!d) return;
    struct dirent *e;
    char path[1024];
    while ((e = readdir(d)) != NULL) {
        if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0) continue;
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        unlink(path);
    }
    closedir(d);
    rmdir(dir);
}

static sw_model *default_model(const sw_fit_options *options) {
    char dir[] = "/tmp/sw_bench_runtime_XXXXXX", manifest[512];
    if (!mkdtemp(dir)) fail("mkdtemp", SW_ERROR_IO, NULL);
    sw_gen_desc gen = {0}; /* the default set */
    sw_error err;
    double t0 = now_s();
    sw_result r = sw_gen_write_set(&gen, dir, NULL, &err);
    if (r != SW_OK) fail("sw_gen_write_set", r, &err);
    snprintf(manifest, sizeof manifest, "%s/manifest.tsv", dir);
    sw_fit fit;
    r = sw_fit_run(manifest, options, &fit, &err);
    if (r != SW_OK) fail("sw_fit_run", r, &err);
    sw_model_data data;
    sw_fit_model_data(&fit, &data);
    sw_model *model = NULL;
    r = sw_model_from_data(&data, NULL, &model, &err);
    if (r != SW_OK) fail("sw_model_from_data", r, &err);
    sw_model_info info;
    sw_model_get_info(model, &info);
    printf("model: the default set generated and fitted in process in %.1f s (%zu bytes)\n", now_s() - t0, info.file_size);
    sw_fit_free(&fit);
    remove_dir(dir);
    return model;
}

/* ---------------------------------------------------------------------------------------
 * The straightforward implementation: what one writes from docs/method.md#4-the-difference-vector
 * and #5-timing without thinking about cost. Per frame: the phase from the cycle line; the own cycle interpolated; the reference
 * time found by a linear scan of tau from its start; for every channel the sum over the
 * selected components of slope_k x slope x e_k(r), each e_k interpolated between reference
 * frames.
 * ------------------------------------------------------------------------------------- */

typedef struct naive_character {
    double phase;
    float slope;
    const float *own;  /* N x C: the level cycle (shared, or a copy of its own) */
    const double *tau; /* M: its time map */
} naive_character;

typedef struct naive_model {
    int C, M, N;
    double duration;       /* T_own */
    sw_model_side side;    /* uphill */
} naive_model;

static void naive_update(const naive_model *nm, naive_character *ch, float dt, float slope) {
    ch->slope = slope;
    double ratio = (nm->side.cycle_intercept + nm->side.cycle_slope * (double)slope) / nm->side.cycle_intercept;
    ch->phase += (double)dt / (nm->duration * ratio);
    ch->phase -= floor(ch->phase);
}

static void naive_pose(const naive_model *nm, const naive_character *ch, float *out) {
    const int C = nm->C, M = nm->M, N = nm->N;
    double t = ch->phase * (N - 1);
    int i = (int)t;
    if (i > N - 2) i = N - 2;
    double f = t - i;
    int m = 0;
    while (m < M - 2 && ch->tau[m + 1] <= t) m++;
    double r = m + (t - ch->tau[m]) / (ch->tau[m + 1] - ch->tau[m]);
    if (r > M - 1) r = M - 1;
    double g = r - m;
    for (int c = 0; c < C; c++) {
        double a = ch->own[i * C + c], b = ch->own[(i + 1) * C + c];
        double own = a + f * (b - a);
        double delta = 0.0;
        for (int k = 0; k < nm->side.component_count; k++) {
            const float *e = nm->side.components + (size_t)k * M * C;
            double e0 = e[m * C + c], e1 = e[(m + 1) * C + c];
            delta += nm->side.slope[k] * (double)ch->slope * (e0 + g * (e1 - e0));
        }
        out[c] = (float)(own + delta);
    }
}

/* ---------------------------------------------------------------------------------------
 * Timing
 * ------------------------------------------------------------------------------------- */

enum { REPS = 15, WORK = 200000 }; /* character-frames per repetition */

typedef enum mode { MODE_CHANNELS, MODE_QUAT, MODE_JOB, MODE_NAIVE, MODE_ADDITIVE, MODE_COUNT } mode;

typedef struct crowd {
    int count, C, J;
    sw_character **chars;
    naive_character *naive;
    float *naive_data;  /* the straightforward characters' own copies (own walks), or NULL */
    float *slopes;
    float *out;        /* count x C */
    float *rotations;  /* count x J x 4 */
    float *roots;      /* count x 3 */
} crowd;

static double checksum;

/* ns per character-frame of one repetition: `frames` frames of every character. */
static double run_once(crowd *cr, const naive_model *nm, mode how) {
    const int frames = WORK / cr->count > 1 ? WORK / cr->count : 1;
    const float dt = 1.0f / 60.0f;
    double t0 = now_s();
    for (int f = 0; f < frames; f++) {
        if (how == MODE_JOB) {
            sw_pose_job job = {0};
            job.characters = cr->chars;
            job.count = (size_t)cr->count;
            job.slopes = cr->slopes;
            job.dt = dt;
            job.out_channels = cr->out;
            job.out_capacity = (size_t)cr->count * (size_t)cr->C;
            job.stride = (size_t)cr->C;
            if (sw_pose_job_run(&job) != SW_OK) fail("sw_pose_job_run", SW_ERROR_INVALID_ARGUMENT, NULL);
        } else {
            for (int i = 0; i < cr->count; i++) {
                float *out = cr->out + (size_t)i * (size_t)cr->C;
                float *rotations = cr->rotations + (size_t)i * (size_t)cr->J * 4, *root = cr->roots + 3 * (size_t)i;
                switch (how) {
                case MODE_CHANNELS:
                    sw_character_update(cr->chars[i], dt, cr->slopes[i]);
                    sw_character_pose(cr->chars[i], out, (size_t)cr->C);
                    break;
                case MODE_QUAT:
                    sw_character_update(cr->chars[i], dt, cr->slopes[i]);
                    sw_character_pose_quat(cr->chars[i], rotations, (size_t)cr->J * 4, root);
                    break;
                case MODE_ADDITIVE:
                    sw_character_update(cr->chars[i], dt, cr->slopes[i]);
                    sw_character_pose_additive(cr->chars[i], SW_ADDITIVE_PRE_MULTIPLY, rotations, (size_t)cr->J * 4,
                                               root);
                    break;
                default:
                    naive_update(nm, &cr->naive[i], dt, cr->slopes[i]);
                    naive_pose(nm, &cr->naive[i], out);
                    break;
                }
            }
        }
        /* One value per frame keeps every frame's work observable. */
        checksum += how == MODE_QUAT || how == MODE_ADDITIVE
                        ? (double)cr->rotations[(size_t)(f % cr->count) * (size_t)cr->J * 4 + (size_t)(f & 3)]
                        : (double)cr->out[(size_t)(f % cr->count) * (size_t)cr->C + (size_t)(f % cr->C)];
    }
    double ns = (now_s() - t0) * 1e9 / ((double)frames * cr->count);
    for (size_t i = 0; i < (size_t)cr->count * (size_t)cr->C; i++) checksum += (double)cr->out[i];
    return ns;
}

/* Best of REPS for every mode, the modes interleaved within each repetition so that a busy
 * machine slows them alike and the ratio stays fair. */
static void run_all(crowd *cr, const naive_model *nm, double best[MODE_COUNT]) {
    for (int k = 0; k < MODE_COUNT; k++) best[k] = INFINITY;
    for (int rep = 0; rep < REPS; rep++)
        for (int k = 0; k < MODE_COUNT; k++) best[k] = fmin(best[k], run_once(cr, nm, (mode)k));
}

typedef struct counting {
    size_t size[2]; /* the first two blocks asked for: the object, then the binding's scratch */
    long allocs;
} counting;

static void *count_alloc(size_t size, void *user) {
    counting *c = user;
    if (c->allocs < 2) c->size[c->allocs] = size;
    c->allocs++;
    return malloc(size);
}

static void count_free(void *ptr, void *user) {
    (void)user;
    free(ptr);
}

static void crowd_make(crowd *cr, const sw_model *model, const sw_walk *walk, const sw_level_cycle *cycle, int count,
                       int own_walks) {
    sw_model_info info;
    sw_model_get_info(model, &info);
    cr->count = count;
    cr->C = info.channel_count;
    cr->J = info.joint_count;
    /* The straightforward characters read the shared walk's data, or with own walks each its
     * own copy (the cycle, then the time map as doubles), so both sides touch as much memory. */
    sw_walk_info wi;
    sw_walk_get_info(walk, &wi);
    const size_t nc = (size_t)cycle->frame_count * (size_t)cr->C, m = (size_t)info.frame_count;
    const size_t pad = (nc + 1) & ~(size_t)1, each = pad + 2 * m; /* floats: N x C, then M doubles */
    cr->naive_data = own_walks ? malloc((size_t)count * each * sizeof(float)) : NULL;
    if (own_walks && !cr->naive_data) fail("malloc", SW_ERROR_OUT_OF_MEMORY, NULL);
    cr->chars = calloc((size_t)count, sizeof *cr->chars);
    cr->naive = calloc((size_t)count, sizeof *cr->naive);
    cr->slopes = calloc((size_t)count, sizeof *cr->slopes);
    cr->out = calloc((size_t)count * (size_t)cr->C, sizeof *cr->out);
    cr->rotations = calloc((size_t)count * (size_t)cr->J * 4, sizeof *cr->rotations);
    cr->roots = calloc((size_t)count * 3, sizeof *cr->roots);
    if (!cr->chars || !cr->naive || !cr->slopes || !cr->out || !cr->rotations || !cr->roots)
        fail("calloc", SW_ERROR_OUT_OF_MEMORY, NULL);
    sw_walk_desc bind = sw_level_cycle_walk_desc(cycle);
    for (int i = 0; i < count; i++) {
        sw_character_desc cd = {0};
        if (own_walks) {
            cd.bind = &bind;
        } else {
            cd.walk = walk;
        }
        cd.start_phase = (float)((i * 0.6180339887) - floor(i * 0.6180339887));
        /* Uphill slopes in (0, 20]: every character takes the full path (0 skips D). */
        cr->slopes[i] = 1.0f + 19.0f * (float)((i * 37) % 100) / 100.0f;
        cd.start_slope = cr->slopes[i];
        sw_result r = sw_character_create(model, &cd, &cr->chars[i]);
        if (r != SW_OK) fail("sw_character_create", r, NULL);
        cr->naive[i] = (naive_character){cd.start_phase, cd.start_slope, cycle->values, wi.time_map};
        if (own_walks) {
            float *own = cr->naive_data + (size_t)i * each;
            double *tau = (double *)(void *)(own + pad); /* pad and each are even: aligned for double */
            memcpy(own, cycle->values, nc * sizeof *own);
            memcpy(tau, wi.time_map, m * sizeof *tau);
            cr->naive[i].own = own;
            cr->naive[i].tau = tau;
        }
    }
}

static void crowd_free(crowd *cr) {
    for (int i = 0; i < cr->count; i++) sw_character_destroy(cr->chars[i]);
    free(cr->chars);
    free(cr->naive);
    free(cr->naive_data);
    free(cr->slopes);
    free(cr->out);
    free(cr->rotations);
    free(cr->roots);
}

/* The straightforward pose against the runtime's, to show both compute the same thing. */
/* The largest difference between the runtime's and the straightforward channel output over 97
 * phases at 17 degrees, apart for rotation channels (degrees, worst[0]) and position channels
 * (cm, worst[1]). The two differ by design where the runtime closes the level cycle at its
 * seam and interpolates it C1 (docs/runtime.md) and the straightforward version reads the raw
 * cycle linearly; the figures say how far. */
static void naive_agreement(const sw_model *model, const sw_walk *walk, const float *own, const naive_model *nm,
                            double worst[2]) {
    float *a = malloc((size_t)nm->C * sizeof *a), *b = malloc((size_t)nm->C * sizeof *b);
    uint8_t *is_position = calloc((size_t)nm->C, 1);
    if (!a || !b || !is_position) fail("malloc", SW_ERROR_OUT_OF_MEMORY, NULL);
    sw_model_info info;
    sw_model_get_info(model, &info);
    for (int j = 0; j < info.joint_count; j++) {
        sw_model_joint joint;
        sw_model_get_joint(model, j, &joint);
        for (int k = 0; k < joint.channel_count; k++) is_position[joint.first_channel + k] = joint.channels[k] < 3;
    }
    worst[0] = worst[1] = 0.0;
    for (int j = 0; j < 97; j++) {
        sw_character_desc cd = {0};
        cd.walk = walk;
        cd.start_phase = (float)j / 97.0f;
        cd.start_slope = 17.0f;
        sw_character *ch;
        if (sw_character_create(model, &cd, &ch) != SW_OK) fail("sw_character_create", SW_ERROR_INVALID_ARGUMENT, NULL);
        sw_walk_info wi;
        sw_walk_get_info(walk, &wi);
        naive_character n = {cd.start_phase, cd.start_slope, own, wi.time_map};
        sw_character_pose(ch, a, (size_t)nm->C);
        naive_pose(nm, &n, b);
        for (int c = 0; c < nm->C; c++) {
            double *w = &worst[is_position[c]];
            *w = fmax(*w, fabs((double)a[c] - (double)b[c]));
        }
        sw_character_destroy(ch);
    }
    free(is_position);
    free(a);
    free(b);
}

/* Binding (sw_walk_create) timed 200 times: best and median (into *median, optional). Returns
 * the last walk (its allocations counted into *walk_bytes). */
static sw_walk *bench_bind(const sw_model *model, const sw_level_cycle *cycle, counting *walk_bytes, double *median) {
    sw_model_info info;
    sw_model_get_info(model, &info);
    sw_walk_desc wd = sw_level_cycle_walk_desc(cycle);
    wd.ground_speed = 0.0f;
    wd.allocator = (sw_allocator){count_alloc, count_free, walk_bytes};
    enum { BINDS = 200 };
    double bind[BINDS];
    sw_walk *walk = NULL;
    for (int i = 0; i < BINDS; i++) {
        *walk_bytes = (counting){{0, 0}, 0};
        double t0 = now_s();
        sw_result r = sw_walk_create(model, &wd, &walk);
        bind[i] = (now_s() - t0) * 1e6;
        if (r != SW_OK) fail("sw_walk_create", r, NULL);
        sw_walk_info wi;
        sw_walk_get_info(walk, &wi);
        checksum += wi.dtw_cost;
        if (i + 1 < BINDS) sw_walk_destroy(walk);
    }
    for (int i = 1; i < BINDS; i++) /* insertion sort for the median */
        for (int j = i; j > 0 && bind[j] < bind[j - 1]; j--) {
            double t = bind[j];
            bind[j] = bind[j - 1];
            bind[j - 1] = t;
        }
    sw_model_alignment al;
    sw_model_get_alignment(model, &al);
    printf("bind (sw_walk_create, N = %d onto M = %d, %s): best %.1f us, median %.1f us\n", cycle->frame_count,
           info.frame_count, sw_alignment_name((sw_alignment)al.method), bind[0], bind[BINDS / 2]);
    if (median) *median = bind[BINDS / 2];
    return walk;
}

/* Memory: the blocks' sizes as the runtime asks its allocator for them. */
static void bench_memory(const sw_model *model, const sw_walk *walk, const sw_level_cycle *cycle,
                         const counting *walk_bytes) {
    counting ch_bytes = {{0, 0}, 0}, own_bytes = {{0, 0}, 0}, lim_bytes = {{0, 0}, 0};
    sw_character_desc cd = {0};
    cd.walk = walk;
    cd.allocator = (sw_allocator){count_alloc, count_free, &ch_bytes};
    sw_character *probe;
    sw_result r;
    if ((r = sw_character_create(model, &cd, &probe)) != SW_OK) fail("sw_character_create", r, NULL);
    sw_character_destroy(probe);
    cd.limits = 1;
    cd.allocator = (sw_allocator){count_alloc, count_free, &lim_bytes};
    if ((r = sw_character_create(model, &cd, &probe)) != SW_OK) fail("sw_character_create", r, NULL);
    sw_character_destroy(probe);
    sw_character_desc od = {0};
    sw_walk_desc own_bind = sw_level_cycle_walk_desc(cycle);
    od.bind = &own_bind;
    od.allocator = (sw_allocator){count_alloc, count_free, &own_bytes};
    if ((r = sw_character_create(model, &od, &probe)) != SW_OK) fail("sw_character_create", r, NULL);
    sw_character_destroy(probe);
    size_t walk_size = 0, walk_scratch = 0;
    if ((r = sw_walk_memory_size(model, cycle->frame_count, &walk_size, &walk_scratch)) != SW_OK)
        fail("sw_walk_memory_size", r, NULL);
    if (walk_size != walk_bytes->size[0] || walk_scratch != walk_bytes->size[1]) {
        fprintf(stderr, "bench_runtime: sw_walk_memory_size says %zu + %zu bytes, the allocator saw %zu + %zu\n",
                walk_size, walk_scratch, walk_bytes->size[0], walk_bytes->size[1]);
        exit(EXIT_FAILURE);
    }
    printf("memory: character over a shared walk %zu bytes (%zu with limits); the shared walk %zu bytes "
           "(+ %zu bytes of scratch while binding); a character with its own walk %zu bytes\n",
           ch_bytes.size[0], lim_bytes.size[0], walk_bytes->size[0], walk_bytes->size[1], own_bytes.size[0]);
}

/* ns per character-frame for 1, 100 and 10,000 characters over a shared walk and 100 with their
 * own walks, each output kind against the straightforward version; then the goals. */
static void bench_frames(const sw_model *model, const sw_walk *walk, const sw_level_cycle *cycle, const naive_model *nm) {
    sw_model_info info;
    sw_model_get_info(model, &info);
    printf("\nns per character-frame (update + pose), best of %d, %d character-frames each:\n", REPS, WORK);
    printf("%-28s %10s %10s %10s %10s %16s %8s\n", "characters", "channels", "quat", "additive", "job",
           "straightforward", "ratio");
    const struct {
        const char *name;
        int count, own;
    } cases[] = {{"1, shared walk", 1, 0}, {"100, shared walk", 100, 0}, {"10000, shared walk", 10000, 0},
                 {"100, own walks", 100, 1}};
    double worst_channels = 0.0, worst_ratio = INFINITY;
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        crowd cr;
        crowd_make(&cr, model, walk, cycle, cases[k].count, cases[k].own);
        double best[MODE_COUNT];
        run_all(&cr, nm, best);
        double channels = best[MODE_CHANNELS], quat = best[MODE_QUAT], job = best[MODE_JOB], naive = best[MODE_NAIVE];
        printf("%-28s %10.1f %10.1f %10.1f %10.1f %16.1f %7.1fx\n", cases[k].name, channels, quat,
               best[MODE_ADDITIVE], job, naive, naive / channels);
        worst_channels = fmax(worst_channels, channels);
        worst_ratio = fmin(worst_ratio, naive / channels);
        crowd_free(&cr);
    }
    printf("\ngoal: <= 150 ns per character-frame with channel output (%d channels): worst %.1f ns, %s\n",
           info.channel_count, worst_channels, worst_channels <= 150.0 ? "met" : "NOT met");
    printf("goal: >= 3x faster than straightforward: worst %.1fx, %s\n", worst_ratio,
           worst_ratio >= 3.0 ? "met" : "NOT met");
}

/* The foot IK and the contact query on top of the quaternion pose, for 100 characters at
 * slopes spread over 0-20 degrees, each moved by its root motion on the plane of its slope. The
 * three loops are interleaved within each repetition, as run_all does. */
static void bench_feet(const sw_model *model, const sw_level_cycle *cycle) {
    sw_model_info info;
    sw_model_get_info(model, &info);
    sw_skeleton skeleton;
    if (sw_gen_standard_skeleton(&skeleton) != SW_OK) fail("sw_gen_standard_skeleton", SW_ERROR_OUT_OF_MEMORY, NULL);
    sw_walk_desc wd = sw_level_cycle_walk_desc(cycle);
    wd.size = sizeof wd;
    wd.right_foot = sw_skeleton_find_foot(&skeleton, 1);
    wd.left_foot = sw_skeleton_find_foot(&skeleton, 0);
    sw_skeleton_free(&skeleton);
    sw_walk *walk = NULL;
    sw_result r = sw_walk_create(model, &wd, &walk);
    if (r != SW_OK) fail("sw_walk_create with feet", r, NULL);
    enum { COUNT = 100 };
    const int J = info.joint_count, frames = WORK / COUNT;
    sw_character *chars[COUNT];
    float slope[COUNT], at[COUNT][3], *q = malloc((size_t)J * 4 * sizeof *q), root[3];
    for (int i = 0; i < COUNT; i++) {
        sw_character_desc cd = {0};
        cd.walk = walk;
        cd.start_phase = (float)i / COUNT;
        slope[i] = 20.0f * (float)i / (COUNT - 1);
        cd.start_slope = slope[i];
        if ((r = sw_character_create(model, &cd, &chars[i])) != SW_OK) fail("sw_character_create", r, NULL);
        at[i][0] = at[i][1] = at[i][2] = 0.0f;
    }
    const float dt = 1.0f / 60.0f;
    double best[3] = {INFINITY, INFINITY, INFINITY};
    for (int rep = 0; rep < REPS; rep++)
        for (int how = 0; how < 3; how++) {
            double t0 = now_s();
            for (int f = 0; f < frames; f++)
                for (int i = 0; i < COUNT; i++) {
                    sw_character_update(chars[i], dt, slope[i]);
                    if (how == 2) {
                        sw_foot_contact contact[2];
                        sw_character_contacts(chars[i], contact);
                        checksum += (double)contact[0].weight + (double)contact[1].events;
                        continue;
                    }
                    sw_character_pose_quat(chars[i], q, (size_t)J * 4, root);
                    if (how == 1) {
                        float step[3];
                        sw_character_root_motion(chars[i], step);
                        sw_foot_ik_input in = {0};
                        in.size = sizeof in;
                        in.weight = 1.0f;
                        float a = slope[i] * 0.017453293f;
                        for (int k = 0; k < 3; k++) in.root_position[k] = at[i][k] += step[k];
                        for (int k = 0; k < 2; k++) {
                            in.ground[k].normal[1] = cosf(a);
                            in.ground[k].normal[2] = -sinf(a);
                        }
                        if (sw_character_foot_ik(chars[i], &in, q, (size_t)J * 4, root, NULL) != SW_OK)
                            fail("sw_character_foot_ik", SW_ERROR_INVALID_ARGUMENT, NULL);
                    }
                    checksum += (double)q[(size_t)(f & 15)] + (double)root[1];
                }
            best[how] = fmin(best[how], (now_s() - t0) * 1e9 / ((double)frames * COUNT));
        }
    printf("\nfeet, %d characters over one walk with its feet, ns per character-frame, best of %d:\n", COUNT, REPS);
    printf("  update + pose_quat %.1f; + foot IK %.1f: the IK %.1f; update + contacts %.1f\n", best[0], best[1],
           best[1] - best[0], best[2]);
    printf("goal: <= 100 ns per character-frame for the foot IK on top of the pose: %.1f ns, %s\n", best[1] - best[0],
           best[1] - best[0] <= 100.0 ? "met" : "NOT met");
    for (int i = 0; i < COUNT; i++) sw_character_destroy(chars[i]);
    free(q);
    sw_walk_destroy(walk);
}

/* Person 0's level walk of the default generator, prepared: the bound cycle. */
static void bench_cycle(const sw_model_info *info, sw_level_cycle *out) {
    sw_gen_desc gen = {0};
    gen.duration_s = 6.0;
    sw_bvh bvh;
    sw_result r = sw_gen_walk(&gen, 0, 0.0, &bvh, NULL);
    if (r != SW_OK) fail("sw_gen_walk", r, NULL);
    if (bvh.skeleton.channel_count != info->channel_count) {
        fprintf(stderr, "bench_runtime: the model has %d channels, the generator's character %d\n",
                info->channel_count, bvh.skeleton.channel_count);
        exit(EXIT_FAILURE);
    }
    sw_error err;
    r = sw_level_cycle_from_bvh(&bvh, NULL, 1.0, out, &err);
    if (r != SW_OK) fail("sw_level_cycle_from_bvh", r, &err);
    sw_bvh_free(&bvh);
}

int main(int argc, char **argv) {
    if (argc > 2) {
        fprintf(stderr, "usage: bench_runtime [MODEL.swm]\n");
        return 2;
    }
    sw_model *model = NULL, *paper = NULL;
    if (argc == 2) {
        sw_result r = sw_model_load_file(argv[1], NULL, &model);
        if (r != SW_OK) fail(argv[1], r, NULL);
        printf("model: %s\n", argv[1]);
    } else {
        model = default_model(NULL);
        /* the paper's alignment, to time binding against: DTW of the whole cycle */
        sw_fit_options o = {0};
        o.alignment = SW_FIT_ALIGNMENT_DTW;
        paper = default_model(&o);
    }
    sw_model_info info;
    sw_model_get_info(model, &info);
    sw_level_cycle cycle;
    bench_cycle(&info, &cycle);
    sw_model_side side;
    if (sw_model_get_side(model, 0, &side) != SW_OK) fail("the model has no uphill side", SW_ERROR_INVALID_ARGUMENT, NULL);
    printf("model: C = %d channels, J = %d joints, M = %d reference frames, K = %d uphill components, %g..%g\n",
           info.channel_count, info.joint_count, info.frame_count, side.component_count, info.parameter_min,
           info.parameter_max);
    printf("cycle: N = %d frames at %g Hz\n", cycle.frame_count, cycle.frame_rate);

    counting walk_bytes = {{0, 0}, 0};
    double median[2];
    sw_walk *walk = bench_bind(model, &cycle, &walk_bytes, &median[0]);
    if (paper) {
        counting paper_bytes = {{0, 0}, 0};
        sw_walk_destroy(bench_bind(paper, &cycle, &paper_bytes, &median[1]));
        printf("bind: the default alignment takes %.2fx the paper's DTW\n", median[0] / median[1]);
    }
    bench_memory(model, walk, &cycle, &walk_bytes);
    /* The straightforward implementation's view of the same walk. */
    sw_walk_info wi;
    sw_walk_get_info(walk, &wi);
    naive_model nm = {info.channel_count, info.frame_count, cycle.frame_count, wi.duration, side};
    double agreement[2];
    naive_agreement(model, walk, cycle.values, &nm, agreement);
    printf("straightforward vs runtime: max |difference| %.2g deg on rotations, %.2g cm on positions (the runtime "
           "closes the cycle at its seam and interpolates it C1, the straightforward version reads it linearly)\n",
           agreement[0], agreement[1]);
    bench_frames(model, walk, &cycle, &nm);
    bench_feet(model, &cycle);
    printf("checksum %.6e\n", checksum);

    sw_walk_destroy(walk);
    sw_level_cycle_free(&cycle);
    sw_model_destroy(model);
    sw_model_destroy(paper);
    return EXIT_SUCCESS;
}
