/*
 * slopewalk/offline/json.h - writing JSON text (offline/io/json.c), as the report, the
 * evaluation and `slopewalk inspect --json` do.
 *
 * Part of the offline API; slopewalk_offline.h includes every part and states the conventions
 * on errors, threads and allocation that hold here too.
 */
#ifndef SLOPEWALK_OFFLINE_JSON_H
#define SLOPEWALK_OFFLINE_JSON_H

#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Writes s to f as a JSON string literal: the quotes around it, '"' and '\' escaped with a
 * backslash, bytes below 0x20 as \u00XX; every other byte as it is (UTF-8 passes through).
 * Inputs: f and s non-NULL (s NUL-terminated). Stream errors are left in ferror(f) for the
 * caller to check once. Allocates nothing; thread-safe on distinct streams. */
void sw_json_write_string(FILE *f, const char *s);

#ifdef __cplusplus
}
#endif

#endif /* SLOPEWALK_OFFLINE_JSON_H */
