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

/* The offline library's own result codes, values of sw_result that the runtime reserves for
 * them (5 to 13) and never returns; sw_result_string names them. Macros of type sw_result
 * rather than a second enum, so they compare and assign as sw_result without a conversion.
 * The offline functions return these and the runtime's codes. */
#define SW_ERROR_EMPTY_INPUT ((sw_result)5)     /* the input has no content (empty or only white space) */
#define SW_ERROR_NOT_BVH ((sw_result)6)         /* the input does not start with HIERARCHY */
#define SW_ERROR_BINARY_DATA ((sw_result)7)     /* the input holds bytes that never occur in a text file (NUL, control) */
#define SW_ERROR_SYNTAX ((sw_result)8)          /* unexpected token: a missing brace, an unknown keyword, ... */
#define SW_ERROR_BAD_CHANNEL ((sw_result)9)     /* a channel name that is not one of the six, or a wrong channel count */
#define SW_ERROR_BAD_NUMBER ((sw_result)10)     /* a token that is not a number, or a number that is not finite */
#define SW_ERROR_FRAME_MISMATCH ((sw_result)11) /* a frame line with too few or too many numbers, or too few frame lines */
#define SW_ERROR_BAD_FRAME_TIME ((sw_result)12) /* Frame Time zero, negative or absurd */
#define SW_ERROR_DUPLICATE_NAME ((sw_result)13) /* two joints with the same name */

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
