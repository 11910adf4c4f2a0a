/*
 * Nothing lost on faults: the tool's outputs under failing writes, fsyncs and renames (the
 * LD_PRELOAD shim tests/fault_shim.c), a file-size limit (setrlimit, SIGXFSZ ignored) and a
 * SIGKILL in the middle of a write. Each time the previous file is still there, byte for
 * byte, and loads; no temporary is left; the exit status is 1 and the message names the file
 * and the step that failed. Plus the writer's handling of links, modes and devices.
 */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "test_util.h"

Suite *sw_faults_suite(void);

/* ---- running the tool with faults ------------------------------------------------------- */

typedef struct fault {
    const char *spec;  /* SW_FAULT, or NULL */
    const char *dir;   /* SW_FAULT_DIR, or NULL */
    int no_tmpfile;    /* SW_FAULT_NO_TMPFILE=1 */
    long fsize_limit;  /* RLIMIT_FSIZE in bytes (SIGXFSZ ignored), or 0 */
    const char *mark;  /* with "stall N": the file whose appearance means "stalled now" */
} fault;

typedef struct outcome {
    int status;        /* exit status, or -signal */
    char out[8192];    /* stdout and stderr */
} outcome;

static char *read_all(const char *path, size_t *size) {
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *data = malloc((size_t)n + 1);
    size_t got = data ? fread(data, 1, (size_t)n, f) : 0;
    fclose(f);
    if (!data || got != (size_t)n) {
        free(data);
        return NULL;
    }
    data[n] = '\0';
    if (size) *size = (size_t)n;
    return data;
}

static int exists(const char *path) {
    struct stat st;
    return stat(path, &st) == 0;
}

/* Runs the tool with args (NULL-terminated) under the fault; with a mark, waits until the tool
 * stalls there and kills it with SIGKILL. */
static void run_tool(const char *work, const fault *fx, const char *const *args, outcome *o) {
    char log[4096];
    snprintf(log, sizeof log, "%s/tool.log", work);
    pid_t pid = fork();
    ck_assert_int_ge(pid, 0);
    if (pid == 0) {
        if (fx->spec) setenv("SW_FAULT", fx->spec, 1);
        if (fx->dir) setenv("SW_FAULT_DIR", fx->dir, 1);
        if (fx->no_tmpfile) setenv("SW_FAULT_NO_TMPFILE", "1", 1);
        if (fx->mark) setenv("SW_FAULT_MARK", fx->mark, 1);
        if (fx->spec || fx->no_tmpfile) {
            setenv("LD_PRELOAD", SW_FAULT_SHIM_PATH, 1);
            /* ASan wants to be first in the library list; the shim has to be before it. */
            char asan[1024];
            const char *old = getenv("ASAN_OPTIONS");
            snprintf(asan, sizeof asan, "%s%sverify_asan_link_order=0", old ? old : "", old && *old ? ":" : "");
            setenv("ASAN_OPTIONS", asan, 1);
        }
        if (fx->fsize_limit) {
            struct rlimit rl = {(rlim_t)fx->fsize_limit, (rlim_t)fx->fsize_limit};
            signal(SIGXFSZ, SIG_IGN); /* ignored signals stay ignored across exec */
            setrlimit(RLIMIT_FSIZE, &rl);
        }
        int fd = open(log, O_WRONLY | O_CREAT | O_TRUNC, 0644);
        dup2(fd, 1);
        dup2(fd, 2);
        char *argv[32] = {strdup(SW_CLI_PATH)};
        for (int i = 0; args[i] && i < 30; i++) argv[i + 1] = strdup(args[i]);
        execv(SW_CLI_PATH, argv);
        _exit(127);
    }
    if (fx->mark) {
        /* up to 5 minutes: the sanitizer build is slow, the machine shared */
        struct timespec tick = {0, 10 * 1000 * 1000};
        for (int i = 0; i < 30000 && !exists(fx->mark); i++) {
            if (waitpid(pid, NULL, WNOHANG) == pid) ck_abort_msg("the tool ended before it stalled");
            nanosleep(&tick, NULL);
        }
        ck_assert_msg(exists(fx->mark), "the tool never reached the stalled write");
        kill(pid, SIGKILL);
    }
    int status;
    ck_assert_int_eq(waitpid(pid, &status, 0), pid);
    o->status = WIFEXITED(status) ? WEXITSTATUS(status) : WIFSIGNALED(status) ? -WTERMSIG(status) : -1000;
    char *text = read_all(log, NULL);
    snprintf(o->out, sizeof o->out, "%s", text ? text : "");
    free(text);
    unlink(log);
}

/* Every entry of dir is one of the names given (NULL-terminated); in particular no hidden
 * temporary (".NAME.PID-NUMBER.tmp") is left. */
static void assert_only(const char *dir, const char *const *names) {
    DIR *d = opendir(dir);
    ck_assert_ptr_nonnull(d);
    struct dirent *e;
    while ((e = readdir(d))) {
        if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0) continue;
        int known = 0;
        for (int i = 0; names[i] && !known; i++) known = strcmp(names[i], e->d_name) == 0;
        ck_assert_msg(known, "%s holds a stray entry '%s'", dir, e->d_name);
    }
    closedir(d);
}

/* Entries of dir whose name starts with '.', except . and .. */
static int hidden_entries(const char *dir, char *first, size_t size) {
    DIR *d = opendir(dir);
    ck_assert_ptr_nonnull(d);
    int n = 0;
    struct dirent *e;
    while ((e = readdir(d))) {
        if (e->d_name[0] != '.' || strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0) continue;
        if (n++ == 0 && first) snprintf(first, size, "%s", e->d_name);
    }
    closedir(d);
    return n;
}

/* ---- the scene: a small generated set and a model fitted from it ---------------------- */

typedef struct scene {
    char work[256];   /* the test's directory */
    char set[512];    /* the generated set */
    char manifest[600];
    char out[512];    /* where the outputs under test live */
    char model[600];  /* out/old.swm, fitted with --frames 32 */
    char *model_bytes;
    size_t model_size;
} scene;

static void scene_open(scene *s) {
    ck_assert_ptr_nonnull(sw_test_temp_dir(s->work, sizeof s->work));
    snprintf(s->set, sizeof s->set, "%s/set", s->work);
    snprintf(s->manifest, sizeof s->manifest, "%s/manifest.tsv", s->set);
    snprintf(s->out, sizeof s->out, "%s/out", s->work);
    snprintf(s->model, sizeof s->model, "%s/old.swm", s->out);
    ck_assert_int_eq(mkdir(s->out, 0755), 0);
    fault none = {0};
    outcome o;
    const char *gen[] = {"gen", "--quiet", "--people", "3", "--slopes", "0,10", "--duration", "3", "--fps", "60",
                         "-o", s->set, NULL};
    run_tool(s->work, &none, gen, &o);
    ck_assert_msg(o.status == 0, "gen: %s", o.out);
    const char *fit[] = {"fit", "--quiet", s->manifest, "--frames", "32", "-o", s->model, NULL};
    run_tool(s->work, &none, fit, &o);
    ck_assert_msg(o.status == 0, "fit: %s", o.out);
    s->model_bytes = read_all(s->model, &s->model_size);
    ck_assert_ptr_nonnull(s->model_bytes);
}

static void scene_close(scene *s) {
    free(s->model_bytes);
    ck_assert_int_eq(sw_test_remove_dir(s->work), 0);
}

/* The previous model is there, byte for byte, and the runtime loads it. */
static void assert_model_unchanged(const scene *s) {
    size_t size;
    char *now = read_all(s->model, &size);
    ck_assert_ptr_nonnull(now);
    ck_assert_uint_eq(size, s->model_size);
    ck_assert_msg(memcmp(now, s->model_bytes, size) == 0, "the previous model changed");
    free(now);
    sw_model *m;
    ck_assert_int_eq(sw_model_load_file(s->model, NULL, &m), SW_OK);
    sw_model_info info;
    sw_model_get_info(m, &info);
    ck_assert_int_eq(info.frame_count, 32);
    sw_model_destroy(m);
}

/* Refits over the model with the default 40 frames (so new bytes differ from the old). */
static void refit(scene *s, const fault *fx, outcome *o) {
    const char *fit[] = {"fit", "--quiet", s->manifest, "-o", s->model, NULL};
    run_tool(s->work, fx, fit, o);
}

static void assert_says(const outcome *o, const char *file, const char *what) {
    char expected[1024];
    snprintf(expected, sizeof expected, "%s: %s", file, what);
    ck_assert_msg(o->status == 1, "status %d, printed: %s", o->status, o->out);
    ck_assert_msg(strstr(o->out, expected), "expected '%s', printed: %s", expected, o->out);
}

/* ---- the model under every fault -------------------------------------------------------- */

static const struct {
    const char *spec;
    int no_tmpfile;
    long fsize_limit;
    const char *says;
} model_faults[] = {
    {"write 1 ENOSPC", 0, 0, "writing failed: No space left on device; the previous file is unchanged"},
    {"write 1 EIO", 0, 0, "writing failed: Input/output error; the previous file is unchanged"},
    {"write 2 ENOSPC", 0, 0, "writing failed: No space left on device"}, /* after a first whole write */
    {"write 1 EDQUOT", 1, 0, "writing failed: Disk quota exceeded"},
    {"write 2 EIO", 1, 0, "writing failed: Input/output error"},
    {"fsync 1 EIO", 0, 0, "flushing to disk (fsync) failed: Input/output error; the previous file is unchanged"},
    {"fsync 1 ENOSPC", 1, 0, "flushing to disk (fsync) failed: No space left on device"},
    {"rename 1 EIO", 0, 0, "replacing the file (rename) failed: Input/output error; the previous file is unchanged"},
    {"rename 1 ENOSPC", 1, 0, "replacing the file (rename) failed: No space left on device"},
    /* ulimit -f (SIGXFSZ ignored): the kernel cuts the write short, then refuses it with EFBIG;
     * 16 KiB falls inside the model (checked below) */
    {NULL, 0, 16384, "writing failed: File too large; the previous file is unchanged"},
};

START_TEST(model_survives_a_failing_call) {
    scene s;
    scene_open(&s);
    if (model_faults[_i].fsize_limit) ck_assert_uint_gt(s.model_size, (size_t)model_faults[_i].fsize_limit);
    fault fx = {model_faults[_i].spec, s.out, model_faults[_i].no_tmpfile, model_faults[_i].fsize_limit, NULL};
    outcome o;
    refit(&s, &fx, &o);
    assert_says(&o, s.model, model_faults[_i].says);
    assert_model_unchanged(&s);
    const char *only[] = {"old.swm", NULL};
    assert_only(s.out, only);
    scene_close(&s);
}
END_TEST

/* A failed flush of the directory comes after the rename: the new file is in place (and says
 * so), nothing else is left. */
START_TEST(model_directory_fsync_failure_is_reported) {
    scene s;
    scene_open(&s);
    fault fx = {"fsync 2 EIO", s.out, 0, 0, NULL};
    outcome o;
    refit(&s, &fx, &o);
    assert_says(&o, s.model, "the file was replaced, but flushing its directory to disk (fsync) failed: "
                             "Input/output error");
    sw_model *m;
    ck_assert_int_eq(sw_model_load_file(s.model, NULL, &m), SW_OK);
    sw_model_info info;
    sw_model_get_info(m, &info);
    ck_assert_int_eq(info.frame_count, 40);
    sw_model_destroy(m);
    const char *only[] = {"old.swm", NULL};
    assert_only(s.out, only);
    scene_close(&s);
}
END_TEST

/* SIGKILL with half the model written: the unnamed temporary dies with the process. */
START_TEST(model_survives_sigkill_mid_write) {
    scene s;
    scene_open(&s);
    char mark[600];
    snprintf(mark, sizeof mark, "%s/stalled", s.work);
    fault fx = {"stall 1", s.out, 0, 0, mark};
    outcome o;
    refit(&s, &fx, &o);
    ck_assert_int_eq(o.status, -SIGKILL);
    assert_model_unchanged(&s);
    const char *only[] = {"old.swm", NULL};
    assert_only(s.out, only);
    scene_close(&s);
}
END_TEST

/* Without O_TMPFILE the temporary has a name, and a SIGKILL leaves it; the next write of the
 * same file removes it (its process is gone). */
START_TEST(named_temporary_of_a_killed_tool_is_removed_by_the_next_write) {
    scene s;
    scene_open(&s);
    char mark[600], stray[256];
    snprintf(mark, sizeof mark, "%s/stalled", s.work);
    fault fx = {"stall 1", s.out, 1, 0, mark};
    outcome o;
    refit(&s, &fx, &o);
    ck_assert_int_eq(o.status, -SIGKILL);
    assert_model_unchanged(&s);
    ck_assert_int_eq(hidden_entries(s.out, stray, sizeof stray), 1);
    ck_assert_msg(strncmp(stray, ".old.swm.", 9) == 0 && strstr(stray, ".tmp"), "stray '%s'", stray);
    fault again = {NULL, NULL, 1, 0, NULL};
    refit(&s, &again, &o);
    ck_assert_msg(o.status == 0, "refit: %s", o.out);
    const char *only[] = {"old.swm", NULL};
    assert_only(s.out, only);
    sw_model *m;
    ck_assert_int_eq(sw_model_load_file(s.model, NULL, &m), SW_OK);
    sw_model_destroy(m);
    scene_close(&s);
}
END_TEST

/* ---- the other outputs -------------------------------------------------------------------- */

/* synth's BVH: the write that fails is in the middle of the file. */
START_TEST(synth_output_survives_a_failing_write) {
    scene s;
    scene_open(&s);
    char level[600], bvh[600];
    snprintf(level, sizeof level, "%s/p1_0.bvh", s.set);
    snprintf(bvh, sizeof bvh, "%s/walk.bvh", s.out);
    const char *synth10[] = {"synth", s.model, level, "--slope", "10", "--cycles", "8", "-o", bvh, NULL};
    fault none = {0};
    outcome o;
    run_tool(s.work, &none, synth10, &o);
    ck_assert_msg(o.status == 0, "synth: %s", o.out);
    size_t old_size;
    char *old = read_all(bvh, &old_size);
    ck_assert_ptr_nonnull(old);
    ck_assert_uint_gt(old_size, 3u << 16); /* several writes of the 64 KiB buffer */
    const char *synth20[] = {"synth", s.model, level, "--slope", "20", "--cycles", "8", "-o", bvh, NULL};
    fault fx = {"write 3 ENOSPC", s.out, 0, 0, NULL};
    run_tool(s.work, &fx, synth20, &o);
    assert_says(&o, bvh, "writing failed: No space left on device; the previous file is unchanged");
    size_t size;
    char *now = read_all(bvh, &size);
    ck_assert_ptr_nonnull(now);
    ck_assert(size == old_size && memcmp(now, old, size) == 0);
    free(now);
    free(old);
    const char *only[] = {"old.swm", "walk.bvh", NULL};
    assert_only(s.out, only);
    scene_close(&s);
}
END_TEST

/* Every BVH in dir reads; returns how many there are. */
static int readable_walks(const char *dir) {
    DIR *d = opendir(dir);
    ck_assert_ptr_nonnull(d);
    int n = 0;
    struct dirent *e;
    while ((e = readdir(d))) {
        size_t len = strlen(e->d_name);
        if (len < 5 || strcmp(e->d_name + len - 4, ".bvh") != 0) continue;
        char path[4096];
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        sw_bvh bvh;
        sw_error err;
        ck_assert_msg(sw_bvh_read_file(path, NULL, &bvh, &err) == SW_OK, "%s: %s", path, err.message);
        sw_bvh_free(&bvh);
        n++;
    }
    closedir(d);
    return n;
}

/* The generator's set rewritten with a fault part way: the manifest (removed first, written
 * last) is absent, every walk there is whole, no temporary is left; the next run completes. */
START_TEST(generated_set_rewritten_under_a_fault_has_no_manifest) {
    scene s;
    scene_open(&s);
    const char *gen2[] = {"gen", "--quiet", "--seed", "2", "--people", "3", "--slopes", "0,10", "--duration", "3",
                          "--fps", "60", "--contacts", "-o", s.set, NULL};
    fault fx = {"write 12 ENOSPC", s.set, 0, 0, NULL};
    outcome o;
    run_tool(s.work, &fx, gen2, &o);
    ck_assert_msg(o.status == 1 && strstr(o.out, "writing failed: No space left on device"), "gen: %s", o.out);
    ck_assert(!exists(s.manifest));
    ck_assert_int_eq(hidden_entries(s.set, NULL, 0), 0);
    ck_assert_int_eq(readable_walks(s.set), 6);
    fault none = {0};
    run_tool(s.work, &none, gen2, &o);
    ck_assert_msg(o.status == 0, "gen: %s", o.out);
    ck_assert(exists(s.manifest));
    sw_manifest m;
    sw_error err;
    ck_assert_int_eq(sw_manifest_read(s.manifest, &m, &err), SW_OK);
    ck_assert_int_eq(m.row_count, 6);
    sw_manifest_free(&m);
    scene_close(&s);
}
END_TEST

/* The report under a fault: index.html (removed first, written last) is absent. */
START_TEST(report_under_a_fault_has_no_index) {
    scene s;
    scene_open(&s);
    char report[600], index[700];
    snprintf(report, sizeof report, "%s/report", s.work);
    snprintf(index, sizeof index, "%s/index.html", report);
    const char *fit[] = {"fit", "--quiet", s.manifest, "-o", s.model, "--report", report, NULL};
    fault none = {0};
    outcome o;
    run_tool(s.work, &none, fit, &o);
    ck_assert_msg(o.status == 0 && exists(index), "fit: %s", o.out);
    for (int at = 1; at <= 4; at++) {
        char spec[32];
        snprintf(spec, sizeof spec, "write %d EIO", at);
        fault fx = {spec, report, 0, 0, NULL};
        run_tool(s.work, &fx, fit, &o);
        ck_assert_msg(o.status == 1 && strstr(o.out, report) && strstr(o.out, "writing failed: Input/output error"),
                      "fault %s: %s", spec, o.out);
        ck_assert(!exists(index));
        ck_assert_int_eq(hidden_entries(report, NULL, 0), 0);
    }
    scene_close(&s);
}
END_TEST

/* eval -o: the table file is replaced whole or not at all. */
START_TEST(eval_output_survives_a_failing_write) {
    scene s;
    scene_open(&s);
    char table[600];
    snprintf(table, sizeof table, "%s/table.md", s.out);
    const char *eval[] = {"eval", "--quiet", "--markdown", "--no-extrapolation", "--frames", "16", s.manifest, "-o", table, NULL};
    fault none = {0};
    outcome o;
    run_tool(s.work, &none, eval, &o);
    ck_assert_msg(o.status == 0, "eval: %s", o.out);
    size_t old_size;
    char *old = read_all(table, &old_size);
    ck_assert_ptr_nonnull(old);
    ck_assert_ptr_nonnull(strstr(old, "| slope_deg | method |"));
    fault fx = {"rename 1 EIO", s.out, 0, 0, NULL};
    const char *json[] = {"eval", "--quiet", "--json", "--no-extrapolation", "--frames", "16", s.manifest, "-o", table, NULL};
    run_tool(s.work, &fx, json, &o);
    assert_says(&o, table, "replacing the file (rename) failed: Input/output error; the previous file is unchanged");
    size_t size;
    char *now = read_all(table, &size);
    ck_assert(now && size == old_size && memcmp(now, old, size) == 0);
    free(now);
    free(old);
    const char *only[] = {"old.swm", "table.md", NULL};
    assert_only(s.out, only);
    scene_close(&s);
}
END_TEST

/* ---- the writer's choices, in process ------------------------------------------------------ */

static void small_walk(sw_bvh *out, double slope) {
    sw_gen_desc d = {0};
    d.people = 1;
    d.duration_s = 1.0;
    d.fps = 30.0;
    ck_assert_int_eq(sw_gen_walk(&d, 0, slope, out, NULL), SW_OK);
}

START_TEST(links_modes_and_devices) {
    char dir[256], file[512], link[512], dangling[512];
    ck_assert_ptr_nonnull(sw_test_temp_dir(dir, sizeof dir));
    snprintf(file, sizeof file, "%s/walk.bvh", dir);
    snprintf(link, sizeof link, "%s/link.bvh", dir);
    snprintf(dangling, sizeof dangling, "%s/dangling.bvh", dir);
    sw_bvh a, b;
    small_walk(&a, 0.0);
    small_walk(&b, 10.0);
    sw_error err;
    /* a new file: 0666 less the umask, as any created file */
    mode_t old_mask = umask(027);
    ck_assert_int_eq(sw_bvh_write_file(&a, file, NULL, &err), SW_OK);
    umask(old_mask);
    struct stat st;
    ck_assert_int_eq(stat(file, &st), 0);
    ck_assert_int_eq(st.st_mode & 07777, 0640);
    /* replacing keeps the old file's permission bits */
    ck_assert_int_eq(chmod(file, 0604), 0);
    ck_assert_int_eq(sw_bvh_write_file(&b, file, NULL, &err), SW_OK);
    ck_assert_int_eq(stat(file, &st), 0);
    ck_assert_int_eq(st.st_mode & 07777, 0604);
    /* a symbolic link is written through and stays a link */
    ck_assert_int_eq(symlink("walk.bvh", link), 0);
    ck_assert_int_eq(sw_bvh_write_file(&a, link, NULL, &err), SW_OK);
    ck_assert_int_eq(lstat(link, &st), 0);
    ck_assert(S_ISLNK(st.st_mode));
    sw_bvh back;
    ck_assert_int_eq(sw_bvh_read_file(file, NULL, &back, &err), SW_OK);
    ck_assert_int_eq(back.frame_count, a.frame_count);
    ck_assert_double_eq_tol(back.values[100], a.values[100], 1e-6 * (1.0 + fabs(a.values[100])));
    sw_bvh_free(&back);
    /* a link to nothing, and a directory, are refused and left alone */
    ck_assert_int_eq(symlink("nowhere.bvh", dangling), 0);
    ck_assert_int_eq(sw_bvh_write_file(&a, dangling, NULL, &err), SW_ERROR_IO);
    ck_assert_ptr_nonnull(strstr(err.message, "symbolic link to a missing file"));
    ck_assert_int_eq(sw_bvh_write_file(&a, dir, NULL, &err), SW_ERROR_INVALID_ARGUMENT);
    ck_assert_ptr_nonnull(strstr(err.message, "is a directory"));
    /* a device is written in place and stays a device */
    ck_assert_int_eq(sw_bvh_write_file(&a, "/dev/null", NULL, &err), SW_OK);
    ck_assert_int_eq(stat("/dev/null", &st), 0);
    ck_assert(S_ISCHR(st.st_mode));
    const char *only[] = {"walk.bvh", "link.bvh", "dangling.bvh", NULL};
    assert_only(dir, only);
    sw_bvh_free(&a);
    sw_bvh_free(&b);
    ck_assert_int_eq(sw_test_remove_dir(dir), 0);
}
END_TEST

Suite *sw_faults_suite(void) {
    Suite *s = suite_create("faults");
    TCase *tc = tcase_create("faults");
    tcase_add_loop_test(tc, model_survives_a_failing_call, 0, (int)(sizeof model_faults / sizeof model_faults[0]));
    tcase_add_test(tc, model_directory_fsync_failure_is_reported);
    tcase_add_test(tc, model_survives_sigkill_mid_write);
    tcase_add_test(tc, named_temporary_of_a_killed_tool_is_removed_by_the_next_write);
    tcase_add_test(tc, synth_output_survives_a_failing_write);
    tcase_add_test(tc, generated_set_rewritten_under_a_fault_has_no_manifest);
    tcase_add_test(tc, report_under_a_fault_has_no_index);
    tcase_add_test(tc, eval_output_survives_a_failing_write);
    tcase_add_test(tc, links_modes_and_devices);
    suite_add_tcase(s, tc);
    return s;
}
