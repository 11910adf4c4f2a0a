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

/* Fits the manifest with the default options and loads the model from the fit's data; out_fit
 * (optional) keeps the fit. *what names the step that failed. */
static sw_result fit_and_load(const char *manifest, sw_fit *out_fit, sw_model **out_model, const char **what,
                              sw_error *err) {
    sw_fit fit;
    *what = "sw_fit_run";
    sw_result r = sw_fit_run(manifest, NULL, &fit, err);
    if (r != SW_OK) return r;
    sw_model_data data;
    sw_fit_model_data(&fit, &data);
    *what = "sw_model_from_data";
    r = sw_model_from_data(&data, NULL, out_model, err);
    if (r == SW_OK && out_fit) *out_fit = fit;
    else sw_fit_free(&fit);
    return r;
}

sw_model *sw_test_fit_manifest(const char *manifest) {
    sw_model *model = NULL;
    const char *what;
    sw_error err;
    sw_result r = fit_and_load(manifest, NULL, &model, &what, &err);
    ck_assert_msg(r == SW_OK, "%s: %s: %s", what, err.file, err.message);
    return model;
}

const char *sw_test_temp_dir(char *buf, size_t size) {
    const char *root = getenv("SW_TEST_TMP");
    int n = snprintf(buf, size, "%s/sw_test_XXXXXX", root && *root ? root : "/tmp");
    if (n < 0 || (size_t)n >= size) return NULL;
    return mkdtemp(buf);
}

static char temp_root[64];

const char *sw_test_temp_root_begin(void) {
    snprintf(temp_root, sizeof temp_root, "/tmp/sw_tests_XXXXXX");
    if (!mkdtemp(temp_root) || setenv("SW_TEST_TMP", temp_root, 1) != 0) {
        temp_root[0] = '\0';
        return NULL;
    }
    return temp_root;
}

int sw_test_temp_root_end(void) {
    int r = sw_test_remove_dir(temp_root);
    temp_root[0] = '\0';
    return r;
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

char *sw_test_read_text(const char *path) {
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    char *s = NULL;
    long n = fseek(f, 0, SEEK_END) == 0 ? ftell(f) : -1;
    if (n >= 0 && fseek(f, 0, SEEK_SET) == 0 && (s = malloc((size_t)n + 1)) != NULL) {
        if (fread(s, 1, (size_t)n, f) == (size_t)n) s[n] = '\0';
        else {
            free(s);
            s = NULL;
        }
    }
    fclose(f);
    return s;
}

/* Occurrences of `what` in text. */
static int count_of(const char *text, const char *what) {
    int n = 0;
    for (const char *p = text; (p = strstr(p, what)) != NULL; p += strlen(what)) n++;
    return n;
}

void sw_test_check_report(const sw_fit *fit, const char *dir) {
    char file[4096], want[512];
    snprintf(file, sizeof file, "%s/report.json", dir);
    char *json = sw_test_read_text(file);
    ck_assert_msg(json != NULL, "%s is missing", file);
    snprintf(want, sizeof want, "\"parameter\": \"%s\"", fit->parameter);
    ck_assert_msg(strstr(json, want), "report.json lacks %s", want);
    snprintf(want, sizeof want, "\"frames\": %d,\n  \"channels\": %d,", fit->frames, fit->channels);
    ck_assert_msg(strstr(json, want), "report.json lacks %s", want);
    snprintf(want, sizeof want, "\"reference_sample\": %d,", fit->reference_sample);
    ck_assert_msg(strstr(json, want), "report.json lacks %s", want);
    for (int p = 0; p < fit->person_count; p++) {
        snprintf(want, sizeof want, "\"%s\"", fit->people[p]);
        ck_assert_msg(strstr(json, want), "report.json does not name person %s", fit->people[p]);
    }
    snprintf(want, sizeof want, "\"eigenvalues\": [%.10g", fit->pca.variances[0]);
    ck_assert_msg(strstr(json, want), "report.json lacks %s", want);
    ck_assert_ptr_nonnull(strstr(json, "\"cumulative_contribution\": ["));
    ck_assert_ptr_nonnull(strstr(json, "\"samples\": ["));
    ck_assert_int_eq(count_of(json, "{\"subject\": "), fit->sample_count);
    int depth = 0, min_depth = 0;
    for (const char *p = json; *p; p++) {
        depth += (*p == '{' || *p == '[') - (*p == '}' || *p == ']');
        if (depth < min_depth) min_depth = depth;
    }
    ck_assert_int_eq(depth, 0);
    ck_assert_int_eq(min_depth, 0);
    free(json);

    static const char *const svgs[] = {"fig06_scores_pc1_pc2.svg",  "fig07_cumulative_contribution.svg",
                                       "fig08_r_per_component.svg", "fig09_high_r_component.svg",
                                       "fig10_low_r_component.svg", "fig14_cycle_duration.svg"};
    snprintf(file, sizeof file, "%s/index.html", dir);
    char *html = sw_test_read_text(file);
    ck_assert_msg(html != NULL, "%s is missing", file);
    ck_assert_ptr_nonnull(strstr(html, "<!DOCTYPE html>"));
    ck_assert_ptr_nonnull(strstr(html, "<a href=\"report.json\">"));
    for (size_t i = 0; i < sizeof svgs / sizeof svgs[0]; i++) {
        snprintf(file, sizeof file, "%s/%s", dir, svgs[i]);
        char *svg = sw_test_read_text(file);
        ck_assert_msg(svg != NULL, "%s is missing", svgs[i]);
        ck_assert_msg(strncmp(svg, "<svg", 4) == 0, "%s starts with '%.20s'", svgs[i], svg);
        ck_assert_msg(count_of(svg, "<svg") == 1 && strstr(svg, "</svg>"), "%s is not one closed <svg>", svgs[i]);
        ck_assert_msg(count_of(svg, "<path") + count_of(svg, "<circle") + count_of(svg, "<rect") >= 3,
                      "%s draws nearly nothing", svgs[i]);
        if (i == 0) { /* a marker per sample, and at most one more per person (the legend) */
            int markers = count_of(svg, "<circle");
            ck_assert_msg(markers >= fit->sample_count && markers <= fit->sample_count + fit->person_count,
                          "Fig. 6 has %d markers for %d samples", markers, fit->sample_count);
        }
        if (i == 2)
            ck_assert_int_eq(count_of(svg, "<rect class=\"bar\""), fit->pca.component_count * fit->side_count);
        free(svg);
        snprintf(want, sizeof want, "<img src=\"%s\"", svgs[i]);
        ck_assert_msg(strstr(html, want), "index.html does not show %s", svgs[i]);
    }
    free(html);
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

#if defined(SW_TEST_MALLOC_WRAP)
static size_t fail_size;
static int failures;

void sw_test_fail_malloc(size_t size) {
    fail_size = size;
    failures = 0;
}

int sw_test_malloc_failures(void) { return failures; }

void *__wrap_malloc(size_t size) {
    if (fail_size != 0 && size == fail_size) {
        failures++;
        return NULL;
    }
    return __real_malloc(size);
}
#endif

static void fixture_failed(const char *what, sw_result r, const sw_error *err) {
    fprintf(stderr, "test fixture: %s failed: %s (%s)\n", what, sw_result_string(r), err ? err->message : "");
    exit(EXIT_FAILURE);
}

sw_gen_desc sw_test_small_set(uint64_t seed) {
    static const double slopes[] = {0.0, 10.0};
    sw_gen_desc gen = {0};
    gen.seed = seed;
    gen.people = 2;
    gen.slope_count = 2;
    gen.slopes_deg = slopes;
    gen.duration_s = 5.0;
    return gen;
}

sw_gen_desc sw_test_two_sided_set(void) {
    static const double slopes[] = {-10.0, 0.0, 10.0, 20.0};
    sw_gen_desc gen = {0};
    gen.people = 3;
    gen.slope_count = 4;
    gen.slopes_deg = slopes;
    gen.duration_s = 5.0;
    return gen;
}

void sw_test_fit_model(const sw_gen_desc *gen, sw_fit *out_fit, sw_model **out_model) {
    char dir[256], manifest[512];
    if (!sw_test_temp_dir(dir, sizeof dir)) fixture_failed("mkdtemp", SW_ERROR_IO, NULL);
    sw_error err;
    sw_result r = sw_gen_write_set(gen, dir, NULL, &err);
    if (r != SW_OK) fixture_failed("sw_gen_write_set", r, &err);
    snprintf(manifest, sizeof manifest, "%s/manifest.tsv", dir);
    const char *what;
    r = fit_and_load(manifest, out_fit, out_model, &what, &err);
    if (r != SW_OK) fixture_failed(what, r, &err);
    sw_test_remove_dir(dir);
}

void sw_test_level_cycle(const sw_gen_desc *gen, int person, double slope, sw_level_cycle *out) {
    sw_bvh bvh;
    sw_result r = sw_gen_walk(gen, person, slope, &bvh, NULL);
    if (r != SW_OK) fixture_failed("sw_gen_walk", r, NULL);
    sw_error err;
    r = sw_level_cycle_from_bvh(&bvh, NULL, 1.0, out, &err);
    if (r != SW_OK) fixture_failed("sw_level_cycle_from_bvh", r, &err);
    sw_bvh_free(&bvh);
}
