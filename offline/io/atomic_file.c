/*
 * Atomic file output: temporary file in the target's directory, checked writes, fsync, rename
 * over the target, fsync of the directory. docs/reliability.md says what a reader sees when a
 * write fails or the process dies part way.
 *
 * The bytes reach the file through write(2) called from here (a stdio stream over our own
 * write function), not through stdio's internal write: so the errno of the failing write is
 * the one reported, short writes and EINTR are handled in one place, and the fault-injection
 * shim of the tests (tests/fault_shim.c) can fail or stall any write by interposing write().
 */
#define _GNU_SOURCE /* O_TMPFILE, fopencookie */
#include "io/atomic_file.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "io/error_internal.h"

#define PATH_CAP 4096

/* Where the content goes: the descriptor and the errno of the first failed write. */
typedef struct sink {
    int fd;
    int error;
} sink;

static ssize_t sink_write(void *cookie, const char *buf, size_t size) {
    sink *s = cookie;
    if (s->error) return -1;
    size_t done = 0;
    while (done < size) {
        ssize_t n = write(s->fd, buf + done, size - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            s->error = n < 0 ? errno : EIO;
            break;
        }
        done += (size_t)n;
    }
    return done == size ? (ssize_t)size : -1;
}

/* A stdio stream that writes through sink_write. The descriptor stays open: its owner
 * fsyncs and closes it. */
static FILE *sink_open(sink *s) {
#if defined(__GLIBC__)
    cookie_io_functions_t io = {NULL, sink_write, NULL, NULL};
    FILE *f = fopencookie(s, "w", io);
#else
    int copy = dup(s->fd);
    FILE *f = copy < 0 ? NULL : fdopen(copy, "wb");
    if (!f && copy >= 0) close(copy);
#endif
    if (f) setvbuf(f, NULL, _IOFBF, (size_t)1 << 16);
    return f;
}

/* The job of one sw__write_file call. */
typedef struct job {
    const char *path;   /* as the caller gave it, for messages */
    char target[PATH_CAP]; /* the file that is replaced (a link's target) */
    char dir[PATH_CAP];    /* its directory */
    const char *base;      /* its name inside dir (points into target) */
    char temp[PATH_CAP];   /* the named temporary, once it has a name; else "" */
    int in_place;          /* 1: a device or pipe, written directly */
    int exists;
    mode_t mode;           /* the old file's permission bits */
    sw_error *err;
} job;

/* Fills *err: the step that failed, the system's reason, and what became of an old file. */
static sw_result fail(job *j, const char *what, int error) {
    sw__error_set(j->err, SW_ERROR_IO, j->path, 0, 0, "%s: %s%s", what, strerror(error),
                  j->exists ? "; the previous file is unchanged" : "");
    return SW_ERROR_IO;
}

/* Fills target, dir and base; decides between replacing and writing in place. */
static sw_result resolve(job *j) {
    struct stat st, lst;
    if (!j->path || !j->path[0]) {
        sw__error_set(j->err, SW_ERROR_INVALID_ARGUMENT, "", 0, 0, "no output file name given");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    if (strlen(j->path) >= PATH_CAP) {
        sw__error_set(j->err, SW_ERROR_INVALID_ARGUMENT, j->path, 0, 0, "the path is longer than %d bytes", PATH_CAP - 1);
        return SW_ERROR_INVALID_ARGUMENT;
    }
    snprintf(j->target, sizeof j->target, "%s", j->path);
    if (stat(j->path, &st) == 0) {
        if (S_ISDIR(st.st_mode)) {
            sw__error_set(j->err, SW_ERROR_INVALID_ARGUMENT, j->path, 0, 0, "is a directory, not a file");
            return SW_ERROR_INVALID_ARGUMENT;
        }
        if (!S_ISREG(st.st_mode)) {
            j->in_place = 1;
            return SW_OK;
        }
        if (access(j->path, W_OK) != 0) return fail(j, "the file is not writable", errno);
        j->exists = 1;
        j->mode = st.st_mode & 07777;
        if (lstat(j->path, &lst) == 0 && S_ISLNK(lst.st_mode)) {
            char *real = realpath(j->path, NULL);
            if (!real || strlen(real) >= sizeof j->target) {
                int e = real ? ENAMETOOLONG : errno;
                free(real);
                return fail(j, "cannot resolve the symbolic link", e);
            }
            snprintf(j->target, sizeof j->target, "%s", real);
            free(real);
        }
    } else if (errno != ENOENT) {
        return fail(j, "cannot reach the file", errno);
    } else if (lstat(j->path, &lst) == 0) {
        return fail(j, "is a symbolic link to a missing file", ENOENT);
    }
    char *slash = strrchr(j->target, '/');
    if (!slash) {
        snprintf(j->dir, sizeof j->dir, ".");
        j->base = j->target;
    } else {
        size_t n = slash == j->target ? 1 : (size_t)(slash - j->target);
        memcpy(j->dir, j->target, n);
        j->dir[n] = '\0';
        j->base = slash + 1;
    }
    if (!j->base[0]) {
        sw__error_set(j->err, SW_ERROR_INVALID_ARGUMENT, j->path, 0, 0, "names a directory, not a file");
        return SW_ERROR_INVALID_ARGUMENT;
    }
    return SW_OK;
}

/* A fresh name beside the target: ".NAME.PID-NUMBER.tmp" (hidden, and recognisable). */
static int temp_name(job *j, unsigned attempt) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    unsigned number = (unsigned)t.tv_nsec ^ (attempt * 2654435761u);
    int n = snprintf(j->temp, sizeof j->temp, "%s/.%.180s.%ld-%08x.tmp", j->dir, j->base, (long)getpid(), number);
    return n > 0 && (size_t)n < sizeof j->temp;
}

/* Removes the named temporaries of this target that killed processes left: names of
 * temp_name's form whose PID no longer runs here. (A process of another PID namespace or
 * host writing the same file could lose its temporary this way; its rename then fails and
 * says so, and the target stays whole.) */
static void sweep_stale(const job *j) {
    char prefix[256];
    int n = snprintf(prefix, sizeof prefix, ".%.180s.", j->base);
    DIR *d = opendir(j->dir);
    if (!d || n <= 0) {
        if (d) closedir(d);
        return;
    }
    struct dirent *e;
    while ((e = readdir(d))) {
        if (strncmp(e->d_name, prefix, (size_t)n) != 0) continue;
        const char *rest = e->d_name + n;
        char *end;
        long pid = strtol(rest, &end, 10);
        if (end == rest || pid <= 0 || *end != '-' || strlen(end) != 13 || strcmp(end + 9, ".tmp") != 0) continue;
        if (pid == (long)getpid() || kill((pid_t)pid, 0) == 0 || errno != ESRCH) continue;
        char path[PATH_CAP + 256];
        snprintf(path, sizeof path, "%s/%s", j->dir, e->d_name);
        unlink(path);
    }
    closedir(d);
}

/* Opens the temporary: unnamed where the file system can (nothing is left behind if the
 * process dies), else under a fresh name with O_EXCL. */
static int open_temp(job *j) {
    j->temp[0] = '\0';
#ifdef O_TMPFILE
    int fd = open(j->dir, O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
    if (fd >= 0) {
        /* It is given a name later through /proc; without /proc it never could be. */
        char self[64];
        snprintf(self, sizeof self, "/proc/self/fd/%d", fd);
        struct stat st;
        if (lstat(self, &st) == 0) return fd;
        close(fd);
    } else if (errno != EOPNOTSUPP && errno != EISDIR && errno != EINVAL && errno != ENOENT) {
        return -1;
    }
#endif
    sweep_stale(j);
    for (unsigned attempt = 0; attempt < 100; attempt++) {
        if (!temp_name(j, attempt)) {
            errno = ENAMETOOLONG;
            break;
        }
        int named = open(j->temp, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (named >= 0) return named;
        if (errno != EEXIST) break;
    }
    j->temp[0] = '\0';
    return -1;
}

/* Gives an unnamed temporary its name beside the target. */
static int name_temp(job *j, int fd) {
    char self[64];
    snprintf(self, sizeof self, "/proc/self/fd/%d", fd);
    for (unsigned attempt = 0; attempt < 100; attempt++) {
        if (!temp_name(j, attempt)) {
            errno = ENAMETOOLONG;
            break;
        }
        if (linkat(AT_FDCWD, self, AT_FDCWD, j->temp, AT_SYMLINK_FOLLOW) == 0) return 0;
        if (errno != EEXIST) break;
    }
    j->temp[0] = '\0';
    return -1;
}

static void drop_temp(job *j) {
    if (j->temp[0]) unlink(j->temp);
    j->temp[0] = '\0';
}

/* Runs the writer on the descriptor and checks every step up to data on the disk (fsync).
 * The descriptor stays open. */
static sw_result fill(job *j, int fd, sw__stream_writer write, const void *context) {
    sink s = {fd, 0};
    FILE *f = sink_open(&s);
    if (!f) return fail(j, "cannot open a stream", errno);
    sw_result r = write(f, context, j->err);
    int flushed = fflush(f) == 0 && !ferror(f);
    int error = s.error ? s.error : errno;
    fclose(f);
    if (s.error || (r == SW_OK && !flushed)) return fail(j, "writing failed", error ? error : EIO);
    if (r != SW_OK) {
        if (j->err) snprintf(j->err->file, sizeof j->err->file, "%s", j->path);
        return r;
    }
    if (!j->in_place && fsync(fd) != 0) return fail(j, "flushing to disk (fsync) failed", errno);
    return SW_OK;
}

/* Flushes the directory entry of the renamed file. File systems that cannot fsync a
 * directory say EINVAL; there is nothing more to do on those. */
static sw_result flush_dir(job *j) {
    int fd = open(j->dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    int ok = fd >= 0 && (fsync(fd) == 0 || errno == EINVAL || errno == EROFS);
    int error = errno;
    if (fd >= 0) close(fd);
    if (ok) return SW_OK;
    sw__error_set(j->err, SW_ERROR_IO, j->path, 0, 0,
                  "the file was replaced, but flushing its directory to disk (fsync) failed: %s; "
                  "it may not survive a crash", strerror(error));
    return SW_ERROR_IO;
}

sw_result sw__write_file(const char *path, sw__stream_writer write, const void *context, sw_error *err) {
    job j;
    memset(&j, 0, sizeof j);
    j.path = path;
    j.err = err;
    sw_result r = resolve(&j);
    if (r != SW_OK) return r;
    if (j.in_place) {
        int fd = open(path, O_WRONLY | O_TRUNC | O_CLOEXEC);
        if (fd < 0) return fail(&j, "cannot open the file", errno);
        r = fill(&j, fd, write, context);
        close(fd);
        return r;
    }
    int fd = open_temp(&j);
    if (fd < 0) {
        int e = errno;
        char what[PATH_CAP + 64];
        snprintf(what, sizeof what, "cannot create a temporary file in %s", j.dir);
        return fail(&j, what, e);
    }
    if (j.exists) (void)fchmod(fd, j.mode); /* best effort: some file systems have no modes */
    r = fill(&j, fd, write, context);
    /* An unnamed temporary gets its name only now, when it is complete on the disk: a process
     * killed before this point leaves nothing behind. */
    if (r == SW_OK && !j.temp[0] && name_temp(&j, fd) != 0) r = fail(&j, "cannot name the temporary file", errno);
    if (close(fd) != 0 && errno != EINTR && r == SW_OK) r = fail(&j, "closing failed", errno);
    if (r != SW_OK) {
        drop_temp(&j);
        return r;
    }
    if (rename(j.temp, j.target) != 0) {
        int e = errno;
        drop_temp(&j);
        return fail(&j, "replacing the file (rename) failed", e);
    }
    j.temp[0] = '\0';
    return flush_dir(&j);
}

typedef struct bytes {
    const void *data;
    size_t size;
} bytes;

static sw_result write_bytes(FILE *f, const void *context, sw_error *err) {
    (void)err;
    const bytes *b = context;
    if (b->size) fwrite(b->data, 1, b->size, f);
    return SW_OK;
}

sw_result sw__write_bytes(const char *path, const void *data, size_t size, sw_error *err) {
    bytes b = {data, size};
    return sw__write_file(path, write_bytes, &b, err);
}

int sw__text_open(sw__text_file *t, sw_error *err) {
    memset(t, 0, sizeof *t);
    t->f = open_memstream(&t->data, &t->size);
    if (!t->f) sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, "", 0, 0, "out of memory for a text buffer");
    return t->f != NULL;
}

void sw__text_discard(sw__text_file *t) {
    if (t->f) fclose(t->f);
    free(t->data);
    memset(t, 0, sizeof *t);
}

sw_result sw__text_commit(sw__text_file *t, const char *path, sw_result r, sw_error *err) {
    int failed = fclose(t->f) != 0; /* fixes data and size */
    t->f = NULL;
    if (r == SW_OK && failed) {
        sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, path, 0, 0, "out of memory while building the file");
        r = SW_ERROR_OUT_OF_MEMORY;
    } else if (r == SW_OK) {
        r = sw__write_bytes(path, t->data, t->size, err);
    }
    sw__text_discard(t);
    return r;
}

sw_result sw__remove_if_present(const char *path, sw_error *err) {
    if (unlink(path) == 0 || errno == ENOENT) return SW_OK;
    sw__error_set(err, SW_ERROR_IO, path, 0, 0, "cannot remove the old file: %s", strerror(errno));
    return SW_ERROR_IO;
}
