/* Model files refused with a reason: the runtime loader's own validation (src/model_load.c),
 * run again to say which section and field failed. */
#include <stdlib.h>

#include "slopewalk/offline/model_check.h"
#include "model_check.h"
#include "io/error_internal.h"
#include "io/fs.h"

sw_result sw_model_check_memory(const void *data, size_t size, const char *name, sw_error *err) {
    sw__error_clear(err);
    char why[SW_ERROR_MESSAGE_MAX - 48];
    sw_result r = sw__model_check(data, size, why, sizeof why);
    if (r != SW_OK) sw__error_set(err, r, name ? name : "<memory>", 0, 0, "%s (%s)", why, sw_result_string(r));
    return r;
}

sw_result sw_model_read_file(const char *path, const sw_model_desc *desc, sw_model **out, sw_error *err) {
    sw__error_clear(err);
    sw_result r = sw_model_load_file(path, desc, out);
    if (r == SW_OK) return r;
    if (!path) {
        sw__error_set(err, r, "", 0, 0, "no model file named");
        return r;
    }
    char *data;
    size_t size;
    sw_error io;
    if (sw__read_file(path, SW_MODEL_MAX_SIZE, &data, &size, &io) != SW_OK) {
        sw__error_set(err, r, path, 0, 0, "cannot load the model: %s", io.message);
        return r;
    }
    sw_result checked = sw_model_check_memory(data, size, path, err);
    free(data);
    if (checked == SW_OK) /* the bytes are fine: the load failed for another reason */
        sw__error_set(err, r, path, 0, 0, "cannot load the model: %s", sw_result_string(r));
    return r;
}
