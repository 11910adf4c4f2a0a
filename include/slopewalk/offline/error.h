/*
 * slopewalk/offline/error.h - where and why an offline call failed (offline/io/error.c).
 *
 * Part of the offline API; slopewalk_offline.h includes every part and states the conventions
 * on errors, threads and allocation that hold here too.
 */
#ifndef SLOPEWALK_OFFLINE_ERROR_H
#define SLOPEWALK_OFFLINE_ERROR_H

#include <stdio.h>

#include "../slopewalk.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SW_ERROR_FILE_MAX 256
#define SW_ERROR_MESSAGE_MAX 320

/* Where and why a call failed. line and column are 1-based; 0 when they do not apply. */
typedef struct sw_error {
    sw_result result;
    char file[SW_ERROR_FILE_MAX];       /* the file name as given (or the name for memory input) */
    int line;
    int column;
    char message[SW_ERROR_MESSAGE_MAX]; /* one sentence, no trailing newline */
} sw_error;

/* Writes "file:line:column: message" (line and column left out when 0) and a newline. */
void sw_error_print(const sw_error *err, FILE *stream);

#ifdef __cplusplus
}
#endif

#endif /* SLOPEWALK_OFFLINE_ERROR_H */
