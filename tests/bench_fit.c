/* bench_fit: how long the offline fit takes and where the time goes.
 *
 *   bench_fit [--quick]
 *
 * Generates the default set (6 people x 0, 5, 10, 15, 20 degrees x 20 s at 120 fps) and a set
 * 10 times larger in people (60 people x 5 slopes x 20 s: ten times the files, the samples and
 * the level walks) into a temporary directory, times sw_fit_run on each (best of 3, one
 * thread), then times the fit's phases by running the same modules itself: reading the BVH
 * files, finding and preparing each clip's cycle, choosing the reference (DTW of every level
 * cycle against every other), aligning every sample (DTW) and the PCA. It prints whether the
 * target holds: the default set fits in under 0.5 s on one core. --quick skips the large set. Not a test: it prints. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "slopewalk/slopewalk_offline.h"

static double now(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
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
    FILE *f = fopen(m->rows[i].path, "rb");
    if (f) {
        fseek(f, 0, SEEK_END);
        out->bytes += ftell(f);
        fclose(f);
    }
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

/* Step 3a: the reference, the level cycle with the least summed DTW cost to the other level
 * cycles (timed into out->reference); -1 on failure. */
static int time_reference(const sw_manifest *m, const clips *c, const sw_dtw_options *dopt, phases *out) {
    sw_error err;
    int best = -1, ok = 1;
    double best_cost = INFINITY, t0 = now();
    for (int i = 0; i < c->n && ok; i++) {
        if (m->rows[i].value != 0.0) continue;
        double cost = 0;
        for (int k = 0; k < c->n && ok; k++) {
            if (k == i || m->rows[k].value != 0.0) continue;
            sw_dtw_result d;
            if (sw_dtw_align(c->cycles[i], c->frames[i], c->cycles[k], c->frames[k], c->channels, c->weights, dopt,
                             &d, &err) != SW_OK)
                ok = fail("dtw", &err);
            cost += d.cost;
            sw_dtw_result_free(&d);
        }
        if (cost < best_cost) {
            best_cost = cost;
            best = i;
        }
    }
    out->reference = now() - t0;
    return ok ? best : -1;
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

static int bench_set(const char *dir, int people, phases *p) {
    sw_gen_desc desc = {0};
    desc.people = people;
    sw_error err;
    double t0 = now();
    if (sw_gen_write_set(&desc, dir, NULL, &err) != SW_OK) return fail("gen", &err);
    printf("generated %d people x 5 slopes x 20 s into %s in %.2f s\n", people, dir, now() - t0);
    char manifest[512];
    snprintf(manifest, sizeof manifest, "%s/manifest.tsv", dir);
    memset(p, 0, sizeof *p);
    p->total = INFINITY;
    for (int run = 0; run < 3; run++) {
        sw_fit fit;
        t0 = now();
        if (sw_fit_run(manifest, NULL, &fit, &err) != SW_OK) return fail("fit", &err);
        double t = now() - t0;
        if (t < p->total) p->total = t;
        if (run == 0) {
            sw_model_data data;
            sw_fit_model_data(&fit, &data);
            unsigned char *bytes;
            size_t size;
            if (sw_model_write_memory(&data, &bytes, &size, &err) == SW_OK) {
                printf("  %d of %d components selected, model %zu bytes\n", fit.sides[0].selected_count,
                       fit.pca.component_count, size);
                free(bytes);
            }
        }
        sw_fit_free(&fit);
    }
    return time_phases(manifest, p);
}

static void print_phases(const char *name, const phases *p) {
    double sum = p->read + p->cycles + p->reference + p->dtw + p->pca;
    printf("%s: %d samples, %.1f MB of BVH\n", name, p->samples, (double)p->bytes / 1e6);
    printf("  sw_fit_run (best of 3)       %8.3f s\n", p->total);
    printf("  phases, timed by hand:\n");
    printf("    reading the BVH files      %8.3f s  %5.1f %%\n", p->read, 100 * p->read / sum);
    printf("    cycles (find, medoid, prep)%8.3f s  %5.1f %%\n", p->cycles, 100 * p->cycles / sum);
    printf("    reference (level medoid)   %8.3f s  %5.1f %%\n", p->reference, 100 * p->reference / sum);
    printf("    DTW of every sample        %8.3f s  %5.1f %%\n", p->dtw, 100 * p->dtw / sum);
    printf("    PCA                        %8.3f s  %5.1f %%\n", p->pca, 100 * p->pca / sum);
    printf("    sum                        %8.3f s\n", sum);
}

int main(int argc, char **argv) {
    int quick = argc > 1 && strcmp(argv[1], "--quick") == 0;
    char dir[] = "/tmp/sw_bench_fit_XXXXXX";
    if (!mkdtemp(dir)) {
        perror("mkdtemp");
        return 1;
    }
    char small_dir[64], large_dir[64];
    snprintf(small_dir, sizeof small_dir, "%s/default", dir);
    snprintf(large_dir, sizeof large_dir, "%s/large", dir);
    phases small, large;
    int ok = bench_set(small_dir, 6, &small);
    if (ok) print_phases("default set (6 people x 5 slopes x 20 s)", &small);
    if (ok) printf("goal: the default set in under 0.5 s on one core: %s (%.3f s)\n",
                   small.total < 0.5 ? "met" : "NOT met", small.total);
    if (ok && !quick) {
        ok = bench_set(large_dir, 60, &large);
        if (ok) {
            print_phases("10x set (60 people x 5 slopes x 20 s)", &large);
            printf("growth for 10x the people: total %.1fx, reading %.1fx, cycles %.1fx, reference %.1fx (level walks "
                   "pairwise: O(people^2)), DTW %.1fx, PCA %.1fx\n",
                   large.total / small.total, large.read / small.read, large.cycles / small.cycles,
                   large.reference / small.reference, large.dtw / small.dtw, large.pca / small.pca);
        }
    }
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0) fprintf(stderr, "bench_fit: could not remove %s\n", dir);
    return ok ? 0 : 1;
}
