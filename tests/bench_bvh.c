/*
 * bench_bvh: read speed of sw_bvh_read_memory over the CMU files (SW_CMU_DIR, else the
 * folder beside the project), against a plain strtod loop over the same motion sections.
 * Best of several runs, CLOCK_MONOTONIC, one core. Prints figures and always exits 0.
 */
#define _POSIX_C_SOURCE 200809L /* clock_gettime, opendir */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "slopewalk/slopewalk_offline.h"

enum { MAX_FILES = 256, RUNS = 7, REPEAT = 5 };

typedef struct file_data {
    char name[256];
    char *text; /* NUL-terminated */
    size_t size;
    const char *motion; /* the first frame line */
} file_data;

static double now_s(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static int load(const char *path, file_data *f) {
    FILE *fp = fopen(path, "rb");
    if (!fp) return 0;
    fseek(fp, 0, SEEK_END);
    long size = ftell(fp);
    fseek(fp, 0, SEEK_SET);
    f->text = malloc((size_t)size + 1);
    if (!f->text || fread(f->text, 1, (size_t)size, fp) != (size_t)size) {
        fclose(fp);
        free(f->text);
        return 0;
    }
    fclose(fp);
    f->text[size] = '\0';
    f->size = (size_t)size;
    const char *t = strstr(f->text, "Frame Time:");
    f->motion = t ? t + strcspn(t, "\r\n") : f->text + size;
    return 1;
}

/* The straightforward baseline: strtod over every motion number; returns a checksum. */
static double strtod_loop(const file_data *f, size_t *count) {
    const char *p = f->motion;
    double sum = 0.0;
    for (;;) {
        char *end;
        double v = strtod(p, &end);
        if (end == p) break;
        sum += v;
        (*count)++;
        p = end;
    }
    return sum;
}

int main(void) {
    const char *dir = getenv("SW_CMU_DIR");
    if (!dir || !*dir) dir = SW_CMU_DIR_DEFAULT;
    DIR *d = opendir(dir);
    if (!d) {
        printf("bench_bvh: the CMU folder %s is absent (set SW_CMU_DIR); nothing to time\n", dir);
        return 0;
    }
    static file_data files[MAX_FILES];
    int n = 0;
    size_t total = 0, motion_bytes = 0;
    struct dirent *e;
    while ((e = readdir(d)) != NULL && n < MAX_FILES) {
        size_t len = strlen(e->d_name);
        if (len < 5 || strcmp(e->d_name + len - 4, ".bvh") != 0) continue;
        char path[4096];
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        if (!load(path, &files[n])) continue;
        snprintf(files[n].name, sizeof files[n].name, "%s", e->d_name);
        total += files[n].size;
        motion_bytes += files[n].size - (size_t)(files[n].motion - files[n].text);
        n++;
    }
    closedir(d);
    if (n == 0) {
        printf("bench_bvh: no .bvh files in %s; nothing to time\n", dir);
        return 0;
    }

    double best_read = 1e30, best_strtod = 1e30, checksum = 0.0;
    size_t numbers = 0;
    for (int run = 0; run < RUNS; run++) {
        double t0 = now_s();
        for (int rep = 0; rep < REPEAT; rep++) {
            for (int i = 0; i < n; i++) {
                sw_bvh bvh;
                sw_error err;
                if (sw_bvh_read_memory(files[i].text, files[i].size, files[i].name, NULL, &bvh, &err) !=
                    SW_OK) {
                    printf("bench_bvh: ");
                    sw_error_print(&err, stdout);
                    return 0;
                }
                checksum += bvh.values[0];
                sw_bvh_free(&bvh);
            }
        }
        double t1 = now_s();
        size_t count = 0;
        for (int rep = 0; rep < REPEAT; rep++)
            for (int i = 0; i < n; i++) checksum += strtod_loop(&files[i], &count);
        double t2 = now_s();
        numbers = count / REPEAT;
        if (t1 - t0 < best_read) best_read = t1 - t0;
        if (t2 - t1 < best_strtod) best_strtod = t2 - t1;
    }
    best_read /= REPEAT;
    best_strtod /= REPEAT;
    double mb = (double)total / 1e6, motion_mb = (double)motion_bytes / 1e6;
    printf("bench_bvh: %d files, %.2f MB (%.2f MB of motion), %zu numbers; best of %d runs x %d passes\n", n,
           mb, motion_mb, numbers, RUNS, REPEAT);
    printf("  sw_bvh_read_memory : %8.2f ms per pass  %8.1f MB/s  %7.1f M numbers/s\n", best_read * 1e3,
           mb / best_read, (double)numbers / best_read * 1e-6);
    printf("  strtod loop        : %8.2f ms per pass  %8.1f MB/s  %7.1f M numbers/s (motion only)\n",
           best_strtod * 1e3, motion_mb / best_strtod, (double)numbers / best_strtod * 1e-6);
    printf("  ratio              : the reader (whole files) is %.2fx the strtod loop's time-per-byte speed\n",
           (mb / best_read) / (motion_mb / best_strtod));
    printf("  goal               : >= 150 MB/s: %s  (checksum %g)\n",
           mb / best_read >= 150.0 ? "met" : "NOT met", checksum);
    return 0;
}
