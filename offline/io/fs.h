/* Private: small file-system helpers shared by the offline modules. */
#ifndef SW_OFFLINE_FS_H
#define SW_OFFLINE_FS_H

#include <stddef.h>

#include "slopewalk/offline/error.h"

/* Creates directory `path` and its missing parents (like mkdir -p). An existing directory is
 * fine. Errors: SW_ERROR_IO with the path and the system's reason in *err. */
sw_result sw__mkdir_p(const char *path, sw_error *err);

/* Zero bytes sw__read_file puts after the data: the NUL terminator, and room for scanners
 * that load 8 bytes at a time. */
#define SW__FILE_PADDING 16

/* Reads a whole file into a malloc'ed buffer with SW__FILE_PADDING zero bytes appended (not
 * counted in *out_size), with one read() in the common case. Refuses files over max_size
 * bytes before allocating.
 * Errors: SW_ERROR_IO, SW_ERROR_FILE_TOO_LARGE, SW_ERROR_OUT_OF_MEMORY, with *err filled. */
sw_result sw__read_file(const char *path, size_t max_size, char **out_data, size_t *out_size,
                        sw_error *err);

/* The same for text already in memory: a malloc'ed copy of size bytes with one NUL byte
 * appended, refused over max_size bytes. name is used in *err. Errors:
 * SW_ERROR_INVALID_ARGUMENT (data NULL with a size), SW_ERROR_FILE_TOO_LARGE,
 * SW_ERROR_OUT_OF_MEMORY. */
sw_result sw__copy_text(const void *data, size_t size, size_t max_size, const char *name, char **out_data,
                        sw_error *err);

/* Joins dir and name with one '/' into buf; returns 0 when it does not fit. */
int sw__path_join(char *buf, size_t size, const char *dir, const char *name);

#endif
