/*
 * bench_bvh: read speed of the BVH reader over the CMU files, beside a bare strtod scan.
 *
 *     bench_bvh [--help] [DIR]
 *
 * DIR (else SW_CMU_DIR, else the folder beside the project) holds the .bvh files. Each run
 * times, one after the other on the same files already in memory:
 * - sw_bvh_read_memory on every file (the whole reader: checks, hierarchy, every number
 *   exact, the values array);
 * - the straightforward baseline: strtod over every number of the motion sections, nothing
 *   else (no checks, no stores);
 * and, once per run, sw_bvh_read_file on every file (from the page cache: open, one read,
 * parse). Times are this thread's CPU time (CLOCK_THREAD_CPUTIME_ID), the best of RUNS runs,
 * so that time the scheduler gives other processes on a shared machine is not counted.
 * It prints whether the targets hold: >= 600 MB/s over whole files and >= 4x the strtod
 * scan's bytes per second. Prints figures and always exits 0 (1 on a usage error).
 */
#define _POSIX_C_SOURCE 200809L /* clock_gettime, opendir */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "slopewalk/slopewalk_offline.h"

enum { MAX_FILES = 256, RUNS = 25 };

typedef struct file_data {
    char name[256];
    char path[4096];
    char *text; /* NUL-terminated */
    size_t size;
    const char *motion; /* the first frame line */
} file_data;

static double cpu_s(void) {
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static int load(const char *path, file_data *f) {
    FILE *fp = fopen(path, "rb");
    if (!fp) return 0;
    fseek(fp, 0, SEEK_END);
    long size = ftell(fp);
    fseek(fp, 0, SEEK_SET);
    f->text = size >= 0 ? malloc((size_t)size + 1) : NULL;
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
static double strtod_scan(const file_data *f, size_t *count) {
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

/* One pass of the reader over every file (from memory, or from the files); 0 on an error. */
static int read_all(const file_data *files, int n, int from_files, double *checksum) {
    for (int i = 0; i < n; i++) {
        sw_bvh bvh;
        sw_error err;
        sw_result r = from_files ? sw_bvh_read_file(files[i].path, NULL, &bvh, &err)
                                 : sw_bvh_read_memory(files[i].text, files[i].size, files[i].name, NULL, &bvh, &err);
        if (r != SW_OK) {
            printf("bench_bvh: ");
            sw_error_print(&err, stdout);
            return 0;
        }
        *checksum += bvh.values[0] + bvh.values[(size_t)bvh.frame_count * (size_t)bvh.skeleton.channel_count - 1];
        sw_bvh_free(&bvh);
    }
    return 1;
}

/* The .bvh files of dir into files; returns their count. */
static int load_dir(const char *dir, file_data *files) {
    DIR *d = opendir(dir);
    if (!d) return -1;
    int n = 0;
    struct dirent *e;
    while ((e = readdir(d)) != NULL && n < MAX_FILES) {
        size_t len = strlen(e->d_name);
        if (len < 5 || strcmp(e->d_name + len - 4, ".bvh") != 0) continue;
        snprintf(files[n].path, sizeof files[n].path, "%s/%s", dir, e->d_name);
        if (!load(files[n].path, &files[n])) continue;
        snprintf(files[n].name, sizeof files[n].name, "%s", e->d_name);
        n++;
    }
    closedir(d);
    return n;
}

int main(int argc, char **argv) {
    if (argc > 1 && (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0 || argc > 2 || argv[1][0] == '-')) {
        int help = strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0;
        fprintf(help ? stdout : stderr,
                "usage: bench_bvh [DIR]\n"
                "Times the BVH reader over the .bvh files of DIR (default: $SW_CMU_DIR, else %s)\n"
                "beside a bare strtod scan of the same numbers, best of %d runs of CPU time.\n"
                "Goals: >= 600 MB/s and >= 4x the strtod scan. Not a test: it prints.\n",
                SW_CMU_DIR_DEFAULT, RUNS);
        return help ? 0 : 1;
    }
    const char *dir = argc > 1 ? argv[1] : getenv("SW_CMU_DIR");
    if (!dir || !*dir) dir = SW_CMU_DIR_DEFAULT;
    static file_data files[MAX_FILES];
    int n = load_dir(dir, files);
    if (n <= 0) {
        printf("bench_bvh: %s %s; nothing to time\n", dir, n < 0 ? "is absent (set SW_CMU_DIR)" : "holds no .bvh files");
        return 0;
    }
    size_t total = 0, motion_bytes = 0;
    for (int i = 0; i < n; i++) {
        total += files[i].size;
        motion_bytes += files[i].size - (size_t)(files[i].motion - files[i].text);
    }

    double best_read = 1e30, best_file = 1e30, best_strtod = 1e30, checksum = 0.0;
    size_t numbers = 0;
    for (int run = 0; run < RUNS; run++) {
        double t0 = cpu_s();
        if (!read_all(files, n, 0, &checksum)) return 0;
        double t1 = cpu_s();
        size_t count = 0;
        for (int i = 0; i < n; i++) checksum += strtod_scan(&files[i], &count);
        double t2 = cpu_s();
        if (!read_all(files, n, 1, &checksum)) return 0;
        double t3 = cpu_s();
        numbers = count;
        if (t1 - t0 < best_read) best_read = t1 - t0;
        if (t2 - t1 < best_strtod) best_strtod = t2 - t1;
        if (t3 - t2 < best_file) best_file = t3 - t2;
    }
    double mb = (double)total / 1e6, motion_mb = (double)motion_bytes / 1e6;
    double read_rate = mb / best_read, strtod_rate = motion_mb / best_strtod, ratio = read_rate / strtod_rate;
    printf("bench_bvh: %d files in %s, %.2f MB (%.2f MB of motion), %zu numbers; best of %d runs, CPU time\n", n, dir,
           mb, motion_mb, numbers, RUNS);
    printf("  sw_bvh_read_memory : %8.2f ms per pass  %8.1f MB/s  %7.1f M numbers/s\n", best_read * 1e3, read_rate,
           (double)numbers / best_read * 1e-6);
    printf("  sw_bvh_read_file   : %8.2f ms per pass  %8.1f MB/s  (open, one read, parse; page cache)\n",
           best_file * 1e3, mb / best_file);
    printf("  strtod scan        : %8.2f ms per pass  %8.1f MB/s  %7.1f M numbers/s (motion only)\n",
           best_strtod * 1e3, strtod_rate, (double)numbers / best_strtod * 1e-6);
    printf("  ratio              : the reader (whole files) reads %.2fx the strtod scan's bytes per second\n", ratio);
    printf("  goal >= 600 MB/s   : %s (%.0f MB/s)\n", read_rate >= 600.0 ? "met" : "NOT met", read_rate);
    printf("  goal >= 4x strtod  : %s (%.2fx)  (checksum %g)\n", ratio >= 4.0 ? "met" : "NOT met", ratio, checksum);
    return 0;
}
