/* Small file-system helpers: mkdir -p, whole-file reads, path joins (writes: atomic_file.c). */
#define _POSIX_C_SOURCE 200809L
#include "slopewalk/offline/error.h"
#include "io/fs.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <fcntl.h>
#include <stdint.h>
#include <sys/stat.h>
#include <unistd.h>

#include "io/error_internal.h"

sw_result sw__mkdir_p(const char *path, sw_error *err) {
    char buf[4096];
    size_t n = path ? strlen(path) : 0;
    if (n == 0 || n >= sizeof buf) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, path ? path : "", 0, 0,
                      "the directory name is empty or longer than %zu bytes", sizeof buf - 1);
        return SW_ERROR_INVALID_ARGUMENT;
    }
    memcpy(buf, path, n + 1);
    for (size_t i = 1; i <= n; i++) {
        if (buf[i] != '/' && buf[i] != '\0') continue;
        char saved = buf[i];
        buf[i] = '\0';
        if (mkdir(buf, 0777) != 0 && errno != EEXIST) {
            sw__error_set(err, SW_ERROR_IO, buf, 0, 0, "cannot create the directory: %s", strerror(errno));
            return SW_ERROR_IO;
        }
        buf[i] = saved;
    }
    struct stat st;
    if (stat(path, &st) != 0 || !S_ISDIR(st.st_mode)) {
        sw__error_set(err, SW_ERROR_IO, path, 0, 0, "exists and is not a directory");
        return SW_ERROR_IO;
    }
    return SW_OK;
}

sw_result sw__read_file(const char *path, size_t max_size, char **out_data, size_t *out_size,
                        sw_error *err) {
    *out_data = NULL;
    *out_size = 0;
    int fd = open(path, O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        sw__error_set(err, SW_ERROR_IO, path, 0, 0, "cannot open the file: %s", strerror(errno));
        return SW_ERROR_IO;
    }
    struct stat st;
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        close(fd);
        sw__error_set(err, SW_ERROR_IO, path, 0, 0, "not a regular file");
        return SW_ERROR_IO;
    }
    if ((unsigned long long)st.st_size > (unsigned long long)max_size || (size_t)st.st_size > SIZE_MAX - SW__FILE_PADDING) {
        close(fd);
        sw__error_set(err, SW_ERROR_FILE_TOO_LARGE, path, 0, 0,
                      "the file has %lld bytes, more than the cap of %zu bytes",
                      (long long)st.st_size, max_size);
        return SW_ERROR_FILE_TOO_LARGE;
    }
    size_t size = (size_t)st.st_size;
    char *data = malloc(size + SW__FILE_PADDING);
    if (!data) {
        close(fd);
        sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, path, 0, 0, "out of memory for %zu bytes", size + SW__FILE_PADDING);
        return SW_ERROR_OUT_OF_MEMORY;
    }
    /* One read() normally returns the whole file; the loop covers short reads (signals,
     * special file systems). A file that shrank meanwhile is an error, not a short text. */
    size_t got = 0;
    int error = 0;
    while (got < size) {
        ssize_t n = read(fd, data + got, size - got);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            error = n < 0 ? errno : 0;
            break;
        }
        got += (size_t)n;
    }
    close(fd);
    if (got != size) {
        free(data);
        if (error)
            sw__error_set(err, SW_ERROR_IO, path, 0, 0, "read %zu of %zu bytes: %s", got, size, strerror(error));
        else
            sw__error_set(err, SW_ERROR_IO, path, 0, 0, "read %zu of %zu bytes: the file got shorter while it was read",
                          got, size);
        return SW_ERROR_IO;
    }
    memset(data + size, 0, SW__FILE_PADDING);
    *out_data = data;
    *out_size = size;
    return SW_OK;
}

sw_result sw__copy_text(const void *data, size_t size, size_t max_size, const char *name, char **out_data,
                        sw_error *err) {
    *out_data = NULL;
    if (!data && size) {
        sw__error_set(err, SW_ERROR_INVALID_ARGUMENT, name, 0, 0, "no data for %zu bytes", size);
        return SW_ERROR_INVALID_ARGUMENT;
    }
    if (size > max_size) {
        sw__error_set(err, SW_ERROR_FILE_TOO_LARGE, name, 0, 0, "the file has %zu bytes, more than the cap of %zu bytes",
                      size, max_size);
        return SW_ERROR_FILE_TOO_LARGE;
    }
    char *copy = malloc(size + 1);
    if (!copy) {
        sw__error_set(err, SW_ERROR_OUT_OF_MEMORY, name, 0, 0, "out of memory for %zu bytes", size + 1);
        return SW_ERROR_OUT_OF_MEMORY;
    }
    if (size) memcpy(copy, data, size);
    copy[size] = '\0';
    *out_data = copy;
    return SW_OK;
}

int sw__path_join(char *buf, size_t size, const char *dir, const char *name) {
    size_t dn = strlen(dir);
    while (dn > 1 && dir[dn - 1] == '/') dn--;
    int n = snprintf(buf, size, "%.*s/%s", (int)dn, dir, name);
    return n >= 0 && (size_t)n < size;
}
