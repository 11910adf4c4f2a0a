/*
 * Fault injection for the tests (LD_PRELOAD): makes the system calls of the offline library's
 * file writer (offline/io/atomic_file.c) fail or stall, in an unmodified slopewalk binary.
 *
 *   SW_FAULT="write N ERRNO"  the Nth write(2) to a regular file writes half its bytes and
 *                             returns short; it and every later one then fail with ERRNO
 *                             (a disk that is full stays full)
 *   SW_FAULT="fsync N ERRNO"  the Nth fsync(2) fails (the file's, then its directory's)
 *   SW_FAULT="rename N ERRNO" the Nth rename(2) fails
 *   SW_FAULT="stall N"        the Nth write writes half its bytes, creates the file named by
 *                             SW_FAULT_MARK and waits forever (for the test's SIGKILL)
 *   SW_FAULT_DIR=DIR          count only calls on files in DIR (and DIR itself); default all
 *   SW_FAULT_NO_TMPFILE=1     open(O_TMPFILE) fails with EOPNOTSUPP, as on file systems
 *                             without unnamed temporary files
 * ERRNO is ENOSPC, EIO, EDQUOT or EFBIG.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* The next definition of a libc function (POSIX allows the object-to-function conversion
 * dlsym needs; memcpy keeps ISO C quiet about it). */
static void next(const char *name, void *fn, size_t size) {
    void *p = dlsym(RTLD_NEXT, name);
    memcpy(fn, &p, size);
}

enum { OP_NONE, OP_WRITE, OP_FSYNC, OP_RENAME, OP_STALL };

static struct {
    int ready, op, at, error, seen, failing, no_tmpfile;
    char dir[4096];
} fault;

static void setup(void) {
    if (fault.ready) return;
    fault.ready = 1;
    const char *spec = getenv("SW_FAULT"), *dir = getenv("SW_FAULT_DIR"), *no_tmp = getenv("SW_FAULT_NO_TMPFILE");
    fault.no_tmpfile = no_tmp && strcmp(no_tmp, "1") == 0;
    if (dir) snprintf(fault.dir, sizeof fault.dir, "%s", dir);
    char op[16] = "", err[16] = "";
    if (!spec || sscanf(spec, "%15s %d %15s", op, &fault.at, err) < 2) return;
    fault.op = strcmp(op, "write") == 0 ? OP_WRITE : strcmp(op, "fsync") == 0 ? OP_FSYNC
             : strcmp(op, "rename") == 0 ? OP_RENAME : strcmp(op, "stall") == 0 ? OP_STALL : OP_NONE;
    fault.error = strcmp(err, "ENOSPC") == 0 ? ENOSPC : strcmp(err, "EDQUOT") == 0 ? EDQUOT
                : strcmp(err, "EFBIG") == 0 ? EFBIG : EIO;
}

/* Whether path lies in SW_FAULT_DIR (everything does when it is unset). */
static int in_dir(const char *path) {
    size_t n = strlen(fault.dir);
    return n == 0 || (strncmp(path, fault.dir, n) == 0 && (path[n] == '/' || path[n] == '\0'));
}

static int fd_in_dir(int fd) {
    char link[64], path[4096];
    snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
    ssize_t n = readlink(link, path, sizeof path - 1);
    if (n < 0) return fault.dir[0] == '\0';
    path[n] = '\0';
    return in_dir(path);
}

/* 1 when this call is the one (or, for writes, one after the one) that fails. */
static int hit(int op) {
    setup();
    if (fault.op != op && !(op == OP_WRITE && fault.op == OP_STALL)) return 0;
    if (fault.failing) return 1;
    if (++fault.seen != fault.at) return 0;
    if (op == OP_WRITE) fault.failing = 1;
    return 1;
}

ssize_t write(int fd, const void *buf, size_t count) {
    static ssize_t (*real)(int, const void *, size_t);
    if (!real) next("write", &real, sizeof real);
    struct stat st;
    setup();
    if (fault.op == OP_NONE || fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || !fd_in_dir(fd)) return real(fd, buf, count);
    int first = !fault.failing;
    if (!hit(OP_WRITE)) return real(fd, buf, count);
    if (first && count > 1) {
        ssize_t half = real(fd, buf, count / 2);
        if (fault.op == OP_STALL) {
            const char *mark = getenv("SW_FAULT_MARK");
            if (mark) close(open(mark, O_WRONLY | O_CREAT | O_TRUNC, 0644));
            for (;;) pause();
        }
        return half;
    }
    errno = fault.error;
    return -1;
}

int fsync(int fd) {
    static int (*real)(int);
    if (!real) next("fsync", &real, sizeof real);
    setup();
    if (fault.op == OP_FSYNC && fd_in_dir(fd) && hit(OP_FSYNC)) {
        errno = fault.error;
        return -1;
    }
    return real(fd);
}

int rename(const char *from, const char *to) {
    static int (*real)(const char *, const char *);
    if (!real) next("rename", &real, sizeof real);
    setup();
    if (fault.op == OP_RENAME && in_dir(to) && hit(OP_RENAME)) {
        errno = fault.error;
        return -1;
    }
    return real(from, to);
}

static int open_with(const char *name, const char *path, int flags, va_list args) {
    int (*real)(const char *, int, ...);
    next(name, &real, sizeof real);
    mode_t mode = (flags & O_CREAT) || (flags & O_TMPFILE) == O_TMPFILE ? (mode_t)va_arg(args, int) : 0;
    setup();
    if (fault.no_tmpfile && (flags & O_TMPFILE) == O_TMPFILE) {
        errno = EOPNOTSUPP;
        return -1;
    }
    return real(path, flags, mode);
}

int open(const char *path, int flags, ...) {
    va_list args;
    va_start(args, flags);
    int fd = open_with("open", path, flags, args);
    va_end(args);
    return fd;
}

int open64(const char *path, int flags, ...) {
    va_list args;
    va_start(args, flags);
    int fd = open_with("open64", path, flags, args);
    va_end(args);
    return fd;
}
