/* Private: the one way the offline library writes a file (docs/reliability.md). */
#ifndef SW_OFFLINE_ATOMIC_FILE_H
#define SW_OFFLINE_ATOMIC_FILE_H

#include <stddef.h>
#include <stdio.h>

#include "slopewalk/offline/error.h"

/* Writes the content of a file into f; returns SW_OK or a result with *err filled. Write
 * errors on f need no checking here: the caller of the writer checks them all. */
typedef sw_result (*sw__stream_writer)(FILE *f, const void *context, sw_error *err);

/*
 * Writes `path` atomically: the content goes to a temporary file in the same directory (an
 * unnamed O_TMPFILE where the file system has them, else a unique name opened with O_EXCL),
 * mode 0666 less the umask for a new file and the old file's permission bits when it replaces
 * one; every write is checked; the file is flushed (fsync) and then renamed over `path`, and
 * the directory is flushed after the rename. A symbolic link is written through (the link
 * stays a link). A target that exists and is not a regular file (a device such as /dev/null,
 * a pipe) is written in place, since there is nothing to replace.
 *
 * On any failure before the rename the temporary is removed and `path` is left as it was;
 * *err names `path` and says which step failed with the system's reason ("writing failed:
 * No space left on device; the previous file is unchanged"). A failed flush of the directory
 * after the rename is reported too (the new file is in place, but may not survive a crash).
 * Named temporaries that killed processes left beside the target are removed first.
 * Errors: SW_ERROR_INVALID_ARGUMENT (no path, a directory), SW_ERROR_IO, and whatever the
 * writer returns.
 */
sw_result sw__write_file(const char *path, sw__stream_writer write, const void *context, sw_error *err);

/* The same for bytes already in memory. */
sw_result sw__write_bytes(const char *path, const void *data, size_t size, sw_error *err);

/*
 * A text file built in memory while other files are written, then written atomically at the
 * end: the manifest of a set, which lists the set's files and so comes after them (a set
 * whose manifest exists is complete). sw__text_open: 1, or 0 when out of memory (*err set).
 * sw__text_commit writes `path` when `r` is SW_OK and returns the outcome (else returns `r`
 * without writing); it frees the buffer either way. sw__text_discard only frees.
 */
typedef struct sw__text_file {
    FILE *f;
    char *data;
    size_t size;
} sw__text_file;
int sw__text_open(sw__text_file *t, sw_error *err);
sw_result sw__text_commit(sw__text_file *t, const char *path, sw_result r, sw_error *err);
void sw__text_discard(sw__text_file *t);

/* Removes `path` if it is there: the first step of rewriting a set, whose manifest goes
 * first and comes back last. Errors: SW_ERROR_IO. */
sw_result sw__remove_if_present(const char *path, sw_error *err);

#endif
