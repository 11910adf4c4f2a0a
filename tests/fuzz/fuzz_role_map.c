/* libFuzzer target: the role map parser on arbitrary bytes, and a map that parses applied to the
 * standard character (scripts/fuzz.sh runs it). */
#include <stddef.h>
#include <stdint.h>

#include "slopewalk/slopewalk_offline.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    static sw_skeleton skeleton;
    if (!skeleton.joints && sw_gen_standard_skeleton(&skeleton) != SW_OK) return 0;
    sw_role_map map;
    sw_error err;
    if (sw_role_map_read_memory(data, size, "fuzz", &map, &err) == SW_OK) {
        sw_roles roles;
        sw_roles_find(&skeleton, NULL, &map, "fuzz", &roles, &err);
        sw_role_map_free(&map);
    }
    return 0;
}
