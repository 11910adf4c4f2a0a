/* Private: the model loader's validation with its reason, for the offline tool's messages
 * (the runtime returns only a result code: it has no message channel). */
#ifndef SW_MODEL_CHECK_H
#define SW_MODEL_CHECK_H

#include <stddef.h>

#include "slopewalk/slopewalk.h"

/* Validates a model file exactly as sw_model_load_memory does (the same checks in the same
 * order, allocating nothing) and writes into why (why_size bytes, optional) the section, the
 * field and the value that failed: "SKEL, joint 3 (RightUpLeg) parent: 7 is not an earlier
 * joint". Returns the code sw_model_load_memory returns for these bytes (short of running out
 * of memory), SW_OK with why empty for a valid file. Thread-safe. */
sw_result sw__model_check(const void *data, size_t size, char *why, size_t why_size);

#endif
