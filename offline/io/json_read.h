/* Private: a small JSON reader (RFC 8259) for the files the offline tools take in, such as
 * per-person gait curves (gait_curves.c). Input is untrusted: every error names the line and
 * column, nesting and size are capped, nothing is read past the buffer. */
#ifndef SW_OFFLINE_JSON_READ_H
#define SW_OFFLINE_JSON_READ_H

#include <stddef.h>

#include "slopewalk/offline/error.h"

#define SW__JSON_MAX_DEPTH 64
#define SW__JSON_MAX_SIZE ((size_t)64 << 20) /* bytes of text */

typedef enum sw__json_type {
    SW__JSON_NULL = 0,
    SW__JSON_FALSE,
    SW__JSON_TRUE,
    SW__JSON_NUMBER,
    SW__JSON_STRING,
    SW__JSON_ARRAY,
    SW__JSON_OBJECT
} sw__json_type;

/* One value. Arrays and objects own `count` children in `items`; an object's keys are in
 * `keys` (same order). Strings are UTF-8, NUL-terminated (a \u0000 escape is refused, so the
 * length is strlen). line and column (1-based) locate the value's first byte. */
typedef struct sw__json {
    sw__json_type type;
    int line, column;
    double number;       /* SW__JSON_NUMBER; NaN or +-infinity for the tokens below */
    char *string;        /* SW__JSON_STRING */
    int count;           /* SW__JSON_ARRAY, SW__JSON_OBJECT */
    struct sw__json *items;
    char **keys;         /* SW__JSON_OBJECT */
} sw__json;

/*
 * Parses text[0..size) into *out (free with sw__json_free). Besides RFC 8259 it accepts the
 * tokens NaN, Infinity and -Infinity as numbers (Python's json module writes them), so that a
 * caller can refuse them as non-finite values naming the field instead of a syntax error; a
 * number too large for a double becomes +-infinity for the same reason.
 * Errors: SW_ERROR_EMPTY_INPUT (only white space), SW_ERROR_BINARY_DATA (a NUL byte outside a
 * string), SW_ERROR_SYNTAX (anything else malformed, trailing text), SW_ERROR_LIMIT_EXCEEDED
 * (nesting over SW__JSON_MAX_DEPTH, text over SW__JSON_MAX_SIZE), SW_ERROR_OUT_OF_MEMORY; *err
 * gets name, line, column and a sentence. On failure *out is zeroed.
 */
sw_result sw__json_parse(const char *text, size_t size, const char *name, sw__json *out, sw_error *err);
void sw__json_free(sw__json *value);

/* The member `key` of an object, or NULL (also when value is not an object). */
const sw__json *sw__json_member(const sw__json *object, const char *key);

/* "null", "false", "true", "a number", "a string", "an array", "an object". */
const char *sw__json_type_name(sw__json_type type);

#endif
