/*
 * The runtime across threads, as an engine uses it: one model and one walk shared by every
 * thread; pose jobs split across 4 threads; characters (and walks) created and destroyed while
 * other threads pose; one character posed by many threads at once; models loaded at once from
 * the same bytes. Each test compares what the threads computed with the same work done on one
 * thread, bit for bit. scripts/tsan.sh runs this suite under ThreadSanitizer
 * (docs/reliability.md, "Threads").
 */
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"

Suite *sw_threads_suite(void);

enum { THREADS = 4 };

static struct {
    sw_model *model;
    sw_walk *walk;
    sw_level_cycle cycle;
    size_t C, J;
    unsigned char *model_bytes;
    size_t model_size;
} fx;

static void fixture_setup(void) {
    sw_gen_desc gen = sw_test_two_sided_set();
    sw_fit fit;
    sw_test_fit_model(&gen, &fit, &fx.model);
    sw_model_data data;
    sw_fit_model_data(&fit, &data);
    sw_error err;
    if (sw_model_write_memory(&data, &fx.model_bytes, &fx.model_size, &err) != SW_OK) abort();
    sw_fit_free(&fit);
    sw_test_level_cycle(&gen, 1, 0.0, &fx.cycle);
    sw_walk_desc wd = sw_level_cycle_walk_desc(&fx.cycle);
    if (sw_walk_create(fx.model, &wd, &fx.walk) != SW_OK) abort();
    sw_model_info info;
    sw_model_get_info(fx.model, &info);
    fx.C = (size_t)info.channel_count;
    fx.J = (size_t)info.joint_count;
}

static void fixture_teardown(void) {
    sw_walk_destroy(fx.walk);
    sw_model_destroy(fx.model);
    sw_level_cycle_free(&fx.cycle);
    free(fx.model_bytes);
    memset(&fx, 0, sizeof fx);
}

static float slope_at(size_t character, int frame) {
    return -12.0f + 34.0f * (0.5f + 0.5f * sinf(0.023f * (float)frame + 0.61f * (float)character));
}

static sw_character *make_character(size_t i) {
    sw_character_desc cd = {0};
    cd.walk = fx.walk;
    cd.start_phase = (float)(i % 97) / 97.0f;
    cd.start_slope = slope_at(i, 0);
    cd.smoothing_time = i % 3 == 0 ? 0.3f : 0.0f;
    cd.limits = (int)(i % 2);
    sw_character *ch = NULL;
    ck_assert_int_eq(sw_character_create(fx.model, &cd, &ch), SW_OK);
    return ch;
}

/* ---- jobs split across threads ------------------------------------------------------------ */

enum { CROWD = 1024, JOB_FRAMES = 200 };

typedef struct job_thread {
    sw_character **characters;
    size_t first, count, stride;
    float *slopes, *out;
    pthread_barrier_t *barrier;
    int failures;
} job_thread;

static float frame_dt(int f) { return (1.0f + 0.3f * sinf((float)f)) / 60.0f; }

/* Per frame: the slice's job, then wait for the others (an engine's frame). */
static void *run_jobs(void *arg) {
    job_thread *t = arg;
    for (int f = 0; f < JOB_FRAMES; f++) {
        for (size_t i = 0; i < t->count; i++) t->slopes[t->first + i] = slope_at(t->first + i, f);
        sw_pose_job job = {0};
        job.characters = t->characters + t->first;
        job.count = t->count;
        job.slopes = t->slopes + t->first;
        job.dt = frame_dt(f);
        job.out_channels = t->out + t->first * t->stride;
        job.stride = t->stride;
        job.out_capacity = t->count * t->stride;
        t->failures += sw_pose_job_run(&job) != SW_OK;
        pthread_barrier_wait(t->barrier);
    }
    return NULL;
}

START_TEST(jobs_split_across_threads_match_one_job) {
    const size_t stride = fx.C + 3; /* rows wider than a pose, as an engine's might be */
    sw_character **par = malloc(CROWD * sizeof *par), **seq = malloc(CROWD * sizeof *seq);
    float *slopes = malloc(CROWD * sizeof *slopes), *out_par = calloc(CROWD * stride, sizeof *out_par);
    float *out_seq = calloc(CROWD * stride, sizeof *out_seq);
    for (size_t i = 0; i < CROWD; i++) {
        par[i] = make_character(i);
        seq[i] = make_character(i);
    }
    pthread_barrier_t barrier;
    ck_assert_int_eq(pthread_barrier_init(&barrier, NULL, THREADS), 0);
    pthread_t threads[THREADS];
    job_thread work[THREADS];
    for (int t = 0; t < THREADS; t++) {
        /* uneven slices: 0-3 characters more or fewer than a quarter */
        size_t first = (size_t)t * CROWD / THREADS + (t ? (size_t)t : 0), last = (size_t)(t + 1) * CROWD / THREADS + (size_t)(t + 1);
        if (t == THREADS - 1) last = CROWD;
        work[t] = (job_thread){par, first, last - first, stride, slopes, out_par, &barrier, 0};
        ck_assert_int_eq(pthread_create(&threads[t], NULL, run_jobs, &work[t]), 0);
    }
    for (int t = 0; t < THREADS; t++) ck_assert_int_eq(pthread_join(threads[t], NULL), 0);
    pthread_barrier_destroy(&barrier);
    for (int t = 0; t < THREADS; t++) ck_assert_int_eq(work[t].failures, 0);

    /* the same frames as one job on this thread */
    float *seq_slopes = malloc(CROWD * sizeof *seq_slopes);
    for (int f = 0; f < JOB_FRAMES; f++) {
        for (size_t i = 0; i < CROWD; i++) seq_slopes[i] = slope_at(i, f);
        sw_pose_job job = {0};
        job.characters = seq;
        job.count = CROWD;
        job.slopes = seq_slopes;
        job.dt = frame_dt(f);
        job.out_channels = out_seq;
        job.stride = stride;
        job.out_capacity = CROWD * stride;
        ck_assert_int_eq(sw_pose_job_run(&job), SW_OK);
    }
    ck_assert(memcmp(out_par, out_seq, CROWD * stride * sizeof *out_par) == 0);
    for (size_t i = 0; i < CROWD; i++) {
        sw_character_state a, b;
        sw_character_get_state(par[i], &a);
        sw_character_get_state(seq[i], &b);
        ck_assert(memcmp(&a, &b, sizeof a) == 0);
        sw_character_destroy(par[i]);
        sw_character_destroy(seq[i]);
    }
    /* the crowd is not all alike */
    ck_assert(fabsf(out_seq[0] - out_seq[stride * 500]) + fabsf(out_seq[10] - out_seq[stride * 500 + 10]) > 1e-3f);
    free(par);
    free(seq);
    free(slopes);
    free(seq_slopes);
    free(out_par);
    free(out_seq);
}
END_TEST

/* ---- characters and walks created and destroyed while others pose ----------------------- */

enum { POSERS = 2, CHURNERS = 2, POSER_CHARACTERS = 64, POSE_FRAMES = 400, CHURN_ROUNDS = 60 };

typedef struct poser {
    sw_character **characters;
    size_t first;
    float *last; /* POSER_CHARACTERS x C */
} poser;

static void *pose_loop(void *arg) {
    poser *p = arg;
    float *pose = malloc(fx.C * sizeof *pose);
    for (int f = 0; f < POSE_FRAMES; f++)
        for (size_t i = 0; i < POSER_CHARACTERS; i++) {
            sw_character_update(p->characters[i], frame_dt(f), slope_at(p->first + i, f));
            sw_character_pose(p->characters[i], f == POSE_FRAMES - 1 ? p->last + i * fx.C : pose, fx.C);
        }
    free(pose);
    return NULL;
}

typedef struct churner {
    int seed, failures, made;
} churner;

/* Creates and destroys characters over the shared walk, characters binding their own cycle,
 * and walks of their own, checking each against a fresh one made the same way. */
static void *churn_loop(void *arg) {
    churner *c = arg;
    float *a = malloc(fx.C * sizeof *a), *b = malloc(fx.C * sizeof *b);
    for (int round = 0; round < CHURN_ROUNDS; round++) {
        size_t id = (size_t)(c->seed * 1000 + round);
        sw_walk_desc wd = sw_level_cycle_walk_desc(&fx.cycle);
        sw_character_desc cd = {0};
        cd.start_phase = (float)(round % 10) / 10.0f;
        cd.start_slope = slope_at(id, 0);
        sw_walk *own_walk = NULL;
        if (round % 3 == 0) cd.bind = &wd;
        else if (round % 3 == 1) cd.walk = fx.walk;
        else {
            c->failures += sw_walk_create(fx.model, &wd, &own_walk) != SW_OK;
            cd.walk = own_walk;
        }
        sw_character *x = NULL, *y = NULL;
        c->failures += sw_character_create(fx.model, &cd, &x) != SW_OK;
        cd.walk = cd.walk ? fx.walk : NULL; /* the same walk's twin: the same binding */
        c->failures += sw_character_create(fx.model, &cd, &y) != SW_OK;
        for (int f = 0; x && y && f < 20; f++) {
            sw_character_update(x, frame_dt(f), slope_at(id, f));
            sw_character_update(y, frame_dt(f), slope_at(id, f));
            sw_character_pose(x, a, fx.C);
            sw_character_pose(y, b, fx.C);
            c->failures += memcmp(a, b, fx.C * sizeof *a) != 0;
        }
        sw_character_destroy(x);
        sw_character_destroy(y);
        sw_walk_destroy(own_walk);
        c->made += 2;
    }
    free(a);
    free(b);
    return NULL;
}

START_TEST(characters_made_and_destroyed_while_others_pose) {
    sw_character **par = malloc(POSERS * POSER_CHARACTERS * sizeof *par), **seq = malloc(POSERS * POSER_CHARACTERS * sizeof *seq);
    float *last_par = malloc(POSERS * POSER_CHARACTERS * fx.C * sizeof *last_par);
    float *last_seq = malloc(POSERS * POSER_CHARACTERS * fx.C * sizeof *last_seq);
    for (size_t i = 0; i < POSERS * POSER_CHARACTERS; i++) {
        par[i] = make_character(i);
        seq[i] = make_character(i);
    }
    pthread_t threads[POSERS + CHURNERS];
    poser posers[POSERS];
    churner churners[CHURNERS];
    for (int t = 0; t < POSERS; t++) {
        posers[t] = (poser){par + t * POSER_CHARACTERS, (size_t)t * POSER_CHARACTERS, last_par + (size_t)t * POSER_CHARACTERS * fx.C};
        ck_assert_int_eq(pthread_create(&threads[t], NULL, pose_loop, &posers[t]), 0);
    }
    for (int t = 0; t < CHURNERS; t++) {
        churners[t] = (churner){t + 1, 0, 0};
        ck_assert_int_eq(pthread_create(&threads[POSERS + t], NULL, churn_loop, &churners[t]), 0);
    }
    for (int t = 0; t < POSERS + CHURNERS; t++) ck_assert_int_eq(pthread_join(threads[t], NULL), 0);
    for (int t = 0; t < CHURNERS; t++) {
        ck_assert_int_eq(churners[t].failures, 0);
        ck_assert_int_eq(churners[t].made, 2 * CHURN_ROUNDS);
    }
    for (int t = 0; t < POSERS; t++) {
        poser alone = {seq + t * POSER_CHARACTERS, (size_t)t * POSER_CHARACTERS, last_seq + (size_t)t * POSER_CHARACTERS * fx.C};
        pose_loop(&alone);
    }
    ck_assert(memcmp(last_par, last_seq, POSERS * POSER_CHARACTERS * fx.C * sizeof *last_par) == 0);
    for (size_t i = 0; i < POSERS * POSER_CHARACTERS; i++) {
        sw_character_destroy(par[i]);
        sw_character_destroy(seq[i]);
    }
    free(par);
    free(seq);
    free(last_par);
    free(last_seq);
}
END_TEST

/* ---- one character posed by many threads ---------------------------------------------- */

enum { READS = 2000 };

typedef struct reader {
    const sw_character *ch;
    const float *want_pose, *want_quat, *want_add;
    int failures;
} reader;

static void *read_loop(void *arg) {
    reader *r = arg;
    float *pose = malloc(fx.C * sizeof *pose), *q = malloc(4 * fx.J * sizeof *q), root[3];
    for (int i = 0; i < READS; i++) {
        sw_character_pose(r->ch, pose, fx.C);
        r->failures += memcmp(pose, r->want_pose, fx.C * sizeof *pose) != 0;
        sw_character_pose_quat(r->ch, q, 4 * fx.J, root);
        r->failures += memcmp(q, r->want_quat, 4 * fx.J * sizeof *q) != 0;
        sw_character_pose_additive(r->ch, SW_ADDITIVE_POST_MULTIPLY, q, 4 * fx.J, root);
        r->failures += memcmp(q, r->want_add, 4 * fx.J * sizeof *q) != 0;
        sw_character_state st;
        sw_character_get_state(r->ch, &st);
        r->failures += !(st.phase >= 0.0f && st.phase < 1.0f);
    }
    free(pose);
    free(q);
    return NULL;
}

START_TEST(one_character_posed_by_many_threads) {
    sw_character *ch = make_character(7);
    for (int f = 0; f < 37; f++) sw_character_update(ch, frame_dt(f), 14.0f);
    float *pose = malloc(fx.C * sizeof *pose), *q = malloc(4 * fx.J * sizeof *q), *add = malloc(4 * fx.J * sizeof *add), root[3];
    ck_assert_int_eq(sw_character_pose(ch, pose, fx.C), SW_OK);
    ck_assert_int_eq(sw_character_pose_quat(ch, q, 4 * fx.J, root), SW_OK);
    ck_assert_int_eq(sw_character_pose_additive(ch, SW_ADDITIVE_POST_MULTIPLY, add, 4 * fx.J, root), SW_OK);
    pthread_t threads[THREADS];
    reader readers[THREADS];
    for (int t = 0; t < THREADS; t++) {
        readers[t] = (reader){ch, pose, q, add, 0};
        ck_assert_int_eq(pthread_create(&threads[t], NULL, read_loop, &readers[t]), 0);
    }
    for (int t = 0; t < THREADS; t++) ck_assert_int_eq(pthread_join(threads[t], NULL), 0);
    for (int t = 0; t < THREADS; t++) ck_assert_int_eq(readers[t].failures, 0);
    sw_character_destroy(ch);
    free(pose);
    free(q);
    free(add);
}
END_TEST

/* ---- models loaded at once from the same bytes --------------------------------------------- */

typedef struct loader {
    sw_walk_info info;
    double time_map_sum; /* over the reference's frames */
    int failures;
} loader;

static void *load_loop(void *arg) {
    loader *l = arg;
    for (int round = 0; round < 5; round++) {
        sw_model *m = NULL;
        sw_walk *w = NULL;
        l->failures += sw_model_load_memory(fx.model_bytes, fx.model_size, NULL, &m) != SW_OK;
        sw_walk_desc wd = sw_level_cycle_walk_desc(&fx.cycle);
        l->failures += !m || sw_walk_create(m, &wd, &w) != SW_OK;
        if (w) {
            sw_model_info mi;
            sw_model_get_info(m, &mi);
            sw_walk_get_info(w, &l->info);
            l->time_map_sum = 0.0;
            for (int k = 0; k < mi.frame_count; k++) l->time_map_sum += l->info.time_map[k];
        }
        sw_walk_destroy(w);
        sw_model_destroy(m);
    }
    return NULL;
}

START_TEST(models_loaded_and_bound_at_once) {
    pthread_t threads[THREADS];
    loader loaders[THREADS];
    memset(loaders, 0, sizeof loaders);
    for (int t = 0; t < THREADS; t++) ck_assert_int_eq(pthread_create(&threads[t], NULL, load_loop, &loaders[t]), 0);
    for (int t = 0; t < THREADS; t++) ck_assert_int_eq(pthread_join(threads[t], NULL), 0);
    sw_walk_info want;
    sw_walk_get_info(fx.walk, &want);
    sw_model_info mi;
    sw_model_get_info(fx.model, &mi);
    double want_sum = 0.0;
    for (int k = 0; k < mi.frame_count; k++) want_sum += want.time_map[k];
    for (int t = 0; t < THREADS; t++) {
        ck_assert_int_eq(loaders[t].failures, 0);
        ck_assert_int_eq(loaders[t].info.frame_count, want.frame_count);
        ck_assert(loaders[t].info.dtw_cost == want.dtw_cost); /* the same binding, bit for bit */
        ck_assert(loaders[t].time_map_sum == want_sum);
    }
}
END_TEST

Suite *sw_threads_suite(void) {
    Suite *s = suite_create("threads");
    TCase *tc = tcase_create("threads");
    tcase_add_unchecked_fixture(tc, fixture_setup, fixture_teardown);
    tcase_set_timeout(tc, 600); /* ThreadSanitizer runs it 5-15 times slower */
    tcase_add_test(tc, jobs_split_across_threads_match_one_job);
    tcase_add_test(tc, characters_made_and_destroyed_while_others_pose);
    tcase_add_test(tc, one_character_posed_by_many_threads);
    tcase_add_test(tc, models_loaded_and_bound_at_once);
    suite_add_tcase(s, tc);
    return s;
}
