/* The error record every offline call fills. */
#include "slopewalk/offline/error.h"
#include "io/error_internal.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

void sw__error_set(sw_error *err, sw_result result, const char *file, int line, int column,
                   const char *format, ...) {
    if (!err) return;
    err->result = result;
    snprintf(err->file, sizeof err->file, "%s", file ? file : "");
    err->line = line;
    err->column = column;
    va_list args;
    va_start(args, format);
    vsnprintf(err->message, sizeof err->message, format, args);
    va_end(args);
}

void sw__error_clear(sw_error *err) {
    if (err) memset(err, 0, sizeof *err);
}

void sw_error_print(const sw_error *err, FILE *stream) {
    if (!err || !stream) return;
    const char *file = err->file[0] ? err->file : "slopewalk";
    if (err->line > 0 && err->column > 0)
        fprintf(stream, "%s:%d:%d: %s\n", file, err->line, err->column, err->message);
    else if (err->line > 0)
        fprintf(stream, "%s:%d: %s\n", file, err->line, err->message);
    else
        fprintf(stream, "%s: %s\n", file, err->message);
}
