/* bench_fit: how long the offline fit takes, where the time goes, and how it grows.
 *
 *   bench_fit [--quick] [--help]
 *
 * Generates walk sets into a temporary directory and fits them:
 *   1x    the default set: 6 people x the generator's default slopes x 20 s at 120 fps
 *   10x   60 people, the same slopes and clip length (ten times the files and samples)
 *   1x-4s and 100x-4s: 6 and 600 people with 4 s clips (600 people are ten generator runs of
 *         60, seeds 1-10, in one manifest; at 20 s the 100x set would be 4 GB of BVH)
 * For each set it times sw_fit_run in this process (best of 3; 2 for 100x), then the fit's
 * phases one by one, run here through the same library calls the fit makes: reading the BVH
 * files, the cycles (contacts, the representative cycle, preparation), the reference choice,
 * the DTW of every sample onto it, the PCA. It prints the growth from 1x to 10x and from
 * 1x-4s to 100x-4s, and `slopewalk fit` on the default set in fresh processes (wall time, CPU
 * time and page faults, best of 3). In-process times are this thread's CPU time
 * (CLOCK_THREAD_CPUTIME_ID; the fit is single-threaded), so that waiting for a core on a
 * loaded machine is not counted; the fresh processes are timed by the wall clock too, as the
 * target is stated. --quick runs the 1x set and the fresh processes only.
 * It prints whether the targets hold: 10x the people costs <= 10.5x; `slopewalk fit` on the
 * default set <= 0.5 s wall in a fresh process. Not a test: it prints, and exits 1 only when
 * something fails to run. */
#define _POSIX_C_SOURCE 200809L /* mkdtemp, clock_gettime, getrusage */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <time.h>

#include "fit/reference.h"
#include "slopewalk/slopewalk_offline.h"

/* Wall time, and this thread's CPU time (what the phases are measured in, so that a loaded
 * machine's waiting for a core is not counted; the fit is single-threaded). */
static double wall(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static double now(void) {
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

typedef struct phases {
    double total, read, cycles, reference, dtw, pca;
    int samples;
    long long bytes;
} phases;

static int fail(const char *what, const sw_error *err) {
    fprintf(stderr, "bench_fit: %s: ", what);
    sw_error_print(err, stderr);
    return 0;
}

/* What the phases share: every clip's prepared cycle and the DTW weights. */
typedef struct clips {
    int n, channels;
    double **cycles;
    int *frames;
    double *weights;
} clips;

/* Steps 1-2 for clip i: read it (timed into out->read), find and prepare its representative
 * cycle (into out->cycles). */
static int time_clip(const sw_manifest *m, int i, clips *c, phases *out) {
    sw_error err;
    double t0 = now();
    sw_bvh bvh;
    if (sw_bvh_read_file(m->rows[i].path, NULL, &bvh, &err) != SW_OK) return fail("read", &err);
    double t1 = now();
    struct stat st;
    if (stat(m->rows[i].path, &st) == 0) out->bytes += (long long)st.st_size;
    c->channels = bvh.skeleton.channel_count;
    int right = sw_skeleton_find_foot(&bvh.skeleton, 1), left = sw_skeleton_find_foot(&bvh.skeleton, 0);
    if (!c->weights) {
        c->weights = malloc((size_t)c->channels * sizeof *c->weights);
        sw_leg_weights(&bvh.skeleton, right, left, c->weights);
    }
    sw_gait gait;
    int chosen = 0;
    sw_cycle_options co = {NULL, NULL, 0, m->rows[i].path};
    if (sw_gait_find(&bvh, &co, &gait, &err) != SW_OK ||
        sw_gait_representative(&bvh, &gait, c->weights, &chosen, &err) != SW_OK) {
        sw_bvh_free(&bvh);
        return fail("cycle", &err);
    }
    int first = gait.contacts[chosen];
    c->frames[i] = gait.contacts[chosen + 1] - first + 1;
    sw_gait_free(&gait);
    size_t values = (size_t)c->frames[i] * (size_t)c->channels;
    c->cycles[i] = malloc(values * sizeof(double));
    memcpy(c->cycles[i], bvh.values + (size_t)first * (size_t)c->channels, values * sizeof(double));
    sw_cycle_travel travel;
    int ok = sw_cycle_prepare(&bvh.skeleton, c->cycles[i], c->frames[i], bvh.frame_time, NULL, &co, c->cycles[i],
                              &travel, &err) == SW_OK || fail("prepare", &err);
    sw_bvh_free(&bvh);
    out->read += t1 - t0;
    out->cycles += now() - t1;
    return ok;
}

/* Step 3a: the reference level walk, as the fit chooses it (timed into out->reference); -1
 * on failure. */
static int time_reference(const sw_manifest *m, const clips *c, const sw_dtw_options *dopt, phases *out) {
    sw_error err;
    unsigned char *level = malloc((size_t)c->n);
    for (int i = 0; i < c->n; i++) level[i] = m->rows[i].value == 0.0;
    int best = -1;
    double t0 = now();
    if (sw__fit_choose_reference(c->cycles, c->frames, level, c->n, c->channels, c->weights, dopt, &best, &err) != SW_OK) {
        fail("reference", &err);
        best = -1;
    }
    out->reference = now() - t0;
    free(level);
    return best;
}

/* Steps 3b-4: every sample aligned onto the resampled reference (out->dtw), then the PCA
 * (out->pca). */
static int time_align_and_pca(const clips *c, int ref, const sw_dtw_options *dopt, phases *out) {
    sw_error err;
    const int mf = SW_FIT_DEFAULT_FRAMES;
    size_t mc = (size_t)mf * (size_t)c->channels;
    double *reference = malloc(mc * sizeof *reference), *aligned = malloc((size_t)c->n * mc * sizeof *aligned);
    int ok = 1;
    double t0 = now();
    sw_resample_cycle(c->cycles[ref], c->frames[ref], c->channels, mf, reference);
    for (int i = 0; i < c->n && ok; i++) {
        sw_dtw_result d;
        if (sw_dtw_align(reference, mf, c->cycles[i], c->frames[i], c->channels, c->weights, dopt, &d, &err) != SW_OK) {
            ok = fail("dtw", &err);
            break;
        }
        memcpy(aligned + (size_t)i * mc, d.aligned, mc * sizeof *aligned);
        sw_dtw_result_free(&d);
    }
    out->dtw = now() - t0;
    t0 = now();
    sw_pca pca;
    if (ok && sw_pca_fit(aligned, c->n, (int)mc, 0, &pca, &err) != SW_OK) ok = fail("pca", &err);
    out->pca = now() - t0;
    if (ok) sw_pca_free(&pca);
    free(reference);
    free(aligned);
    return ok;
}

/* The fit's steps 1-4 by hand (as offline/fit/fit.c runs them), timed one by one. */
static int time_phases(const char *manifest_path, phases *out) {
    sw_manifest m;
    sw_error err;
    if (sw_manifest_read(manifest_path, &m, &err) != SW_OK) return fail("manifest", &err);
    clips c = {m.row_count, 0, calloc((size_t)m.row_count, sizeof(double *)), calloc((size_t)m.row_count, sizeof(int)),
               NULL};
    out->samples = c.n;
    int ok = 1;
    for (int i = 0; i < c.n && ok; i++) ok = time_clip(&m, i, &c, out);
    sw_dtw_options dopt = {0.2, 2.0, 0, SW_DTW_MERGE_DEFAULT};
    int ref = ok ? time_reference(&m, &c, &dopt, out) : -1;
    ok = ref >= 0 && time_align_and_pca(&c, ref, &dopt, out);
    for (int i = 0; i < c.n; i++) free(c.cycles[i]);
    free(c.cycles);
    free(c.frames);
    free(c.weights);
    sw_manifest_free(&m);
    return ok;
}

/* sw_fit_run on a manifest, best of `runs`, then the phases. */
static int time_set(const char *manifest, int runs, phases *p) {
    sw_error err;
    memset(p, 0, sizeof *p);
    p->total = INFINITY;
    for (int run = 0; run < runs; run++) {
        sw_fit fit;
        double t0 = now();
        if (sw_fit_run(manifest, NULL, &fit, &err) != SW_OK) return fail("fit", &err);
        double t = now() - t0;
        if (t < p->total) p->total = t;
        if (run == 0) printf("  %d of %d components selected\n", fit.sides[0].selected_count, fit.pca.component_count);
        sw_fit_free(&fit);
    }
    return time_phases(manifest, p);
}

/* Generates `people` people (at most SW_GEN_MAX_PEOPLE per generator run: more are several
 * runs with seeds 1, 2, ..., each in its own folder) at the generator's default slopes, clips of
 * `duration` seconds, under dir, with one manifest for them all; returns its path in out. */
static int generate(const char *dir, int people, double duration, char *out, size_t size) {
    const int batch = 60;
    char sub[512];
    snprintf(out, size, "%s/manifest.tsv", dir);
    sw_error err;
    double t0 = wall();
    if (people <= SW_GEN_MAX_PEOPLE) {
        sw_gen_desc desc = {0};
        desc.people = people;
        desc.duration_s = duration;
        if (sw_gen_write_set(&desc, dir, NULL, &err) != SW_OK) return fail("gen", &err);
    } else {
        if (mkdir(dir, 0777) != 0) return 0;
        FILE *f = fopen(out, "w");
        if (!f) return 0;
        fprintf(f, "subject\tslope_deg\tpath\n");
        for (int b = 0; b * batch < people; b++) {
            sw_gen_desc desc = {0};
            desc.seed = (uint64_t)b + 1;
            desc.people = people - b * batch < batch ? people - b * batch : batch;
            desc.duration_s = duration;
            snprintf(sub, sizeof sub, "%s/seed%d", dir, b + 1);
            sw_manifest m;
            char part[600];
            snprintf(part, sizeof part, "%s/manifest.tsv", sub);
            if (sw_gen_write_set(&desc, sub, NULL, &err) != SW_OK) return fclose(f), fail("gen", &err);
            if (sw_manifest_read(part, &m, &err) != SW_OK) return fclose(f), fail("manifest", &err);
            for (int i = 0; i < m.row_count; i++)
                fprintf(f, "s%d_%s\t%g\t%s\n", b + 1, m.rows[i].subject, m.rows[i].value, m.rows[i].path);
            sw_manifest_free(&m);
        }
        if (fclose(f) != 0) return 0;
    }
    printf("generated %d people at the default slopes, %g s clips, into %s in %.1f s\n", people, duration, dir,
           wall() - t0);
    return 1;
}

static void print_phases(const char *name, const phases *p) {
    double sum = p->read + p->cycles + p->reference + p->dtw + p->pca;
    printf("%s: %d samples, %.1f MB of BVH\n", name, p->samples, (double)p->bytes / 1e6);
    printf("  sw_fit_run (best, CPU time)   %8.3f s\n", p->total);
    printf("  phases, timed by hand:\n");
    printf("    reading the BVH files       %8.3f s  %5.1f %%  %6.0f MB/s\n", p->read, 100 * p->read / sum,
           (double)p->bytes / 1e6 / p->read);
    printf("    cycles (find, medoid, prep) %8.3f s  %5.1f %%\n", p->cycles, 100 * p->cycles / sum);
    printf("    reference (nearest mean)    %8.3f s  %5.1f %%\n", p->reference, 100 * p->reference / sum);
    printf("    DTW of every sample         %8.3f s  %5.1f %%\n", p->dtw, 100 * p->dtw / sum);
    printf("    PCA                         %8.3f s  %5.1f %%\n", p->pca, 100 * p->pca / sum);
    printf("    sum                         %8.3f s\n", sum);
}

static void print_growth(const char *what, double factor, const phases *a, const phases *b) {
    printf("growth %s (%gx the samples): sw_fit_run %.2fx; reading %.2fx, cycles %.2fx, reference %.2fx, DTW %.2fx, "
           "PCA %.2fx\n",
           what, factor, b->total / a->total, b->read / a->read, b->cycles / a->cycles, b->reference / a->reference,
           b->dtw / a->dtw, b->pca / a->pca);
}

/* `slopewalk fit MANIFEST -o MODEL` in fresh processes, best of 3: wall, CPU and page faults
 * of the child. */
static int time_fresh_process(const char *manifest, const char *model) {
    char cmd[2048];
    snprintf(cmd, sizeof cmd, "'%s' fit '%s' -o '%s' >/dev/null 2>&1", SW_CLI_PATH, manifest, model);
    double best = INFINITY, best_cpu = 0.0;
    long best_faults = 0;
    for (int run = 0; run < 3; run++) {
        struct rusage r0, r1;
        getrusage(RUSAGE_CHILDREN, &r0);
        double t0 = wall();
        if (system(cmd) != 0) {
            fprintf(stderr, "bench_fit: '%s' failed\n", cmd);
            return 0;
        }
        double t = wall() - t0;
        getrusage(RUSAGE_CHILDREN, &r1);
        double cpu = (double)(r1.ru_utime.tv_sec - r0.ru_utime.tv_sec) + 1e-6 * (double)(r1.ru_utime.tv_usec - r0.ru_utime.tv_usec) +
                     (double)(r1.ru_stime.tv_sec - r0.ru_stime.tv_sec) + 1e-6 * (double)(r1.ru_stime.tv_usec - r0.ru_stime.tv_usec);
        if (t < best) {
            best = t;
            best_cpu = cpu;
            best_faults = r1.ru_minflt - r0.ru_minflt;
        }
    }
    printf("slopewalk fit, default set, fresh process (best of 3): %.3f s wall, %.3f s CPU, %ld page faults\n", best,
           best_cpu, best_faults);
    printf("goal: slopewalk fit on the default set <= 0.5 s wall in a fresh process: %s (%.3f s)\n",
           best <= 0.5 ? "met" : "NOT met", best);
    return 1;
}

int main(int argc, char **argv) {
    int quick = 0;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--quick") == 0) {
            quick = 1;
        } else {
            int help = strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0;
            fprintf(help ? stdout : stderr,
                    "usage: bench_fit [--quick]\n"
                    "Generates walk sets in a temporary directory and times the fit on them: the default set\n"
                    "(6 people x the default slopes x 20 s), 10x the people, and 1x and 100x the people with\n"
                    "4 s clips: sw_fit_run in process and its phases by hand, their growth, and `slopewalk fit`\n"
                    "on the default set in fresh processes. A few minutes; --quick: the default set only.\n"
                    "Goals: 10x the people <= 10.5x the time; slopewalk fit <= 0.5 s wall. Not a test: it prints.\n");
            return help ? 0 : 2;
        }
    }
    char dir[] = "/tmp/sw_bench_fit_XXXXXX";
    if (!mkdtemp(dir)) {
        perror("mkdtemp");
        return 1;
    }
    char sub[64], manifest[600], model[600];
    phases small, large, short_small, short_large;
    snprintf(sub, sizeof sub, "%s/1x", dir);
    int ok = generate(sub, 6, 20.0, manifest, sizeof manifest) && time_set(manifest, 3, &small);
    if (ok) print_phases("1x: the default set (6 people x 20 s)", &small);
    snprintf(model, sizeof model, "%s/default.swm", dir);
    ok = ok && time_fresh_process(manifest, model);
    if (ok && !quick) {
        snprintf(sub, sizeof sub, "%s/10x", dir);
        ok = generate(sub, 60, 20.0, manifest, sizeof manifest) && time_set(manifest, 3, &large);
        if (ok) {
            print_phases("10x: 60 people x 20 s", &large);
            print_growth("1x -> 10x", 10, &small, &large);
            printf("goal: 10x the people costs <= 10.5x: %s (%.2fx)\n", large.total / small.total <= 10.5 ? "met" : "NOT met",
                   large.total / small.total);
        }
        snprintf(sub, sizeof sub, "%s/1x-4s", dir);
        ok = ok && generate(sub, 6, 4.0, manifest, sizeof manifest) && time_set(manifest, 3, &short_small);
        if (ok) print_phases("1x-4s: 6 people x 4 s", &short_small);
        snprintf(sub, sizeof sub, "%s/100x-4s", dir);
        ok = ok && generate(sub, 600, 4.0, manifest, sizeof manifest) && time_set(manifest, 2, &short_large);
        if (ok) {
            print_phases("100x-4s: 600 people x 4 s", &short_large);
            print_growth("1x-4s -> 100x-4s", 100, &short_small, &short_large);
        }
    }
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0) fprintf(stderr, "bench_fit: could not remove %s\n", dir);
    return ok ? 0 : 1;
}
