/* Private: writing JSON text (the report, the evaluation, `slopewalk inspect --json`). */
#ifndef SW_OFFLINE_JSON_H
#define SW_OFFLINE_JSON_H

#include <stdio.h>

/* s as a JSON string literal: quotes, backslashes and control characters escaped. */
void sw__json_string(FILE *f, const char *s);

#endif
