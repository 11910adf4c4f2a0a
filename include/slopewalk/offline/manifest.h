/*
 * slopewalk/offline/manifest.h - manifests: which file is which person at which parameter
 * value (offline/io/manifest.c).
 *
 * Part of the offline API; slopewalk_offline.h includes every part and states the conventions
 * on errors, threads and allocation that hold here too.
 */
#ifndef SLOPEWALK_OFFLINE_MANIFEST_H
#define SLOPEWALK_OFFLINE_MANIFEST_H

#include <stddef.h>

#include "bvh.h"
#include "error.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SW_MANIFEST_MAX_ROWS 100000
#define SW_MANIFEST_MAX_LINE 8192
#define SW_MANIFEST_MAX_SIZE ((size_t)64 << 20) /* bytes of text: 100000 rows of 670 bytes */

/* Memory: the file's text while it is read, then per row this struct (88 bytes), the resolved
 * path and 8 bytes of index; a row repeated is found by hashing, in constant time. */

/* One data row. path is resolved against the manifest's directory (absolute paths kept). */
typedef struct sw_manifest_row {
    char subject[SW_NAME_MAX];
    double value;   /* the parameter (slope in degrees by default) */
    char *path;     /* resolved path, malloc'ed with the manifest */
    int line;       /* 1-based line in the manifest, for messages */
} sw_manifest_row;

typedef struct sw_manifest {
    char parameter[SW_NAME_MAX]; /* the second column's header: "slope_deg", "mud_depth_cm", ... */
    int row_count;
    sw_manifest_row *rows;
} sw_manifest;

/*
 * Reads a manifest: tab-separated, a header line `subject<TAB>PARAMETER<TAB>path`, then one
 * row per file; `#` starts a comment line; empty lines are skipped; LF or CRLF. The parameter
 * is a finite number. A row that repeats a subject and value is an error.
 * Errors: SW_ERROR_IO, SW_ERROR_SYNTAX (columns), SW_ERROR_BAD_NUMBER, SW_ERROR_DUPLICATE_NAME,
 * SW_ERROR_LIMIT_EXCEEDED, SW_ERROR_EMPTY_INPUT (no rows), SW_ERROR_OUT_OF_MEMORY; *err names
 * the manifest and the line.
 */
sw_result sw_manifest_read(const char *path, sw_manifest *out, sw_error *err);
/* The same from memory (data need not be NUL-terminated). name (NULL: "<memory>") is used in
 * messages and as the manifest's path: relative paths are resolved against its directory.
 * Adds SW_ERROR_FILE_TOO_LARGE over SW_MANIFEST_MAX_SIZE bytes. */
sw_result sw_manifest_read_memory(const void *data, size_t size, const char *name, sw_manifest *out,
                                  sw_error *err);
void sw_manifest_free(sw_manifest *manifest);

#ifdef __cplusplus
}
#endif

#endif /* SLOPEWALK_OFFLINE_MANIFEST_H */
