/*
 * slopewalk/offline/model_check.h - model files refused with a reason (offline/io/model_check.c;
 * docs/model-format.md). The runtime's loader returns a result code alone; these run its own
 * validation again and say which section, field and value failed.
 *
 * Part of the offline API; slopewalk_offline.h includes every part and states the conventions
 * on errors, threads and allocation that hold here too.
 */
#ifndef SLOPEWALK_OFFLINE_MODEL_CHECK_H
#define SLOPEWALK_OFFLINE_MODEL_CHECK_H

#include <stddef.h>

#include "../slopewalk.h"
#include "error.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Checks model bytes exactly as the runtime's loader does; when they fail, *err gets the
 * loader's result and a sentence naming the section, the field and the value ("SKEL, joint 3
 * (RightUpLeg) parent: 7 is not an earlier joint"). name (NULL: "<memory>") goes into
 * err->file. Returns the loader's result: SW_OK for bytes it loads. Allocates nothing. */
sw_result sw_model_check_memory(const void *data, size_t size, const char *name, sw_error *err);

/* The runtime's sw_model_load_file, with a message: on failure *err names the file and, for a
 * file the loader refuses, what sw_model_check_memory says. Errors: those of
 * sw_model_load_file. */
sw_result sw_model_read_file(const char *path, const sw_model_desc *desc, sw_model **out, sw_error *err);

#ifdef __cplusplus
}
#endif

#endif /* SLOPEWALK_OFFLINE_MODEL_CHECK_H */
