#define _XOPEN_SOURCE 700 /* nftw */
#include "test_util.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <ftw.h>
#include <sys/stat.h>
#include <sys/wait.h>

const char *const sw_test_cmu_walks[] = {"35_01", "35_02", "35_03", "35_28", "37_01",
                                          "38_01", "38_02", "39_07", "39_08", "39_10", NULL};
const char *const sw_test_cmu_all[] = {"35_01", "35_02", "35_03", "35_28", "37_01", "38_01",
                                        "38_02", "39_07", "39_08", "39_10", "36_01", "35_17",
                                        "131_01_max", NULL};

const char *sw_test_cmu_dir(void) {
    const char *dir = getenv("SW_CMU_DIR");
    if (!dir || !*dir) dir = SW_CMU_DIR_DEFAULT;
    struct stat st;
    if (stat(dir, &st) != 0 || !S_ISDIR(st.st_mode)) return NULL;
    return dir;
}

const char *sw_test_realdata_dir(void) {
    const char *dir = getenv("SW_REALDATA_DIR");
    if (!dir || !*dir) dir = SW_REALDATA_DIR_DEFAULT;
    char path[4096];
    struct stat st;
    snprintf(path, sizeof path, "%s/curves.csv", dir);
    if (stat(path, &st) != 0 || !S_ISREG(st.st_mode)) return NULL;
    snprintf(path, sizeof path, "%s/people.json", dir);
    if (stat(path, &st) != 0 || !S_ISREG(st.st_mode)) return NULL;
    return dir;
}

const char *sw_test_cmu_path(const char *file, char *buf, size_t size) {
    const char *dir = sw_test_cmu_dir();
    if (!dir) return NULL;
    snprintf(buf, size, "%s/%s.bvh", dir, file);
    return buf;
}

void sw_test_skip(const char *what, const char *why) {
    fprintf(stderr, "SKIP %s: %s\n", what, why);
}

sw_model *sw_test_fit_model(const char *manifest) {
    sw_fit fit;
    sw_error err;
    ck_assert_msg(sw_fit_run(manifest, NULL, &fit, &err) == SW_OK, "%s: %s", err.file, err.message);
    sw_model_data data;
    sw_fit_model_data(&fit, &data);
    sw_model *model = NULL;
    sw_result r = sw_model_from_data(&data, NULL, &model, &err);
    sw_fit_free(&fit);
    ck_assert_msg(r == SW_OK, "%s", err.message);
    return model;
}

const char *sw_test_temp_dir(char *buf, size_t size) {
    snprintf(buf, size, "/tmp/sw_test_XXXXXX");
    return mkdtemp(buf);
}

static int remove_entry(const char *path, const struct stat *st, int type, struct FTW *ftw) {
    (void)st;
    (void)type;
    (void)ftw;
    if (remove(path) == 0) return 0;
    fprintf(stderr, "cannot remove %s\n", path);
    return 0; /* go on: remove what can be removed */
}

int sw_test_remove_dir(const char *dir) {
    if (!dir || !dir[0]) return 0;
    struct stat st;
    if (stat(dir, &st) != 0) return 0;
    nftw(dir, remove_entry, 16, FTW_DEPTH | FTW_PHYS);
    return stat(dir, &st) == 0 ? -1 : 0;
}

int sw_test_run_cli(const char *args, char *out, size_t size) {
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "'%s' %s 2>&1", SW_CLI_PATH, args);
    FILE *p = popen(cmd, "r");
    if (!p) return -1;
    size_t n = 0;
    if (size) {
        n = fread(out, 1, size - 1, p);
        out[n] = '\0';
    }
    char sink[4096];
    while (fread(sink, 1, sizeof sink, p) > 0) {
    }
    int status = pclose(p);
    if (status == -1 || !WIFEXITED(status)) return -1;
    return WEXITSTATUS(status);
}
