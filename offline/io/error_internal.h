/* Private: filling sw_error. */
#ifndef SW_OFFLINE_ERROR_H
#define SW_OFFLINE_ERROR_H

#include "slopewalk/offline/error.h"

#if defined(__GNUC__)
#define SW_PRINTF(f, a) __attribute__((format(printf, f, a)))
#else
#define SW_PRINTF(f, a)
#endif

/* Fills *err (when non-NULL) and returns nothing; callers return `result` themselves. */
void sw__error_set(sw_error *err, sw_result result, const char *file, int line, int column,
                   const char *format, ...) SW_PRINTF(6, 7);
void sw__error_clear(sw_error *err);

#endif
