/* libFuzzer target: the BVH reader on arbitrary bytes, and what the tools do next with a clip
 * that reads (scripts/fuzz.sh runs it). */
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>

#include "slopewalk/slopewalk_offline.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    sw_bvh bvh;
    sw_error err;
    sw_bvh_read_options lenient = {1, 0};
    if (sw_bvh_read_memory(data, size, "fuzz", NULL, &bvh, &err) == SW_OK) {
        /* a file that reads must be usable: forward kinematics over it, the up axis
         * detected and changed, and a rotation order changed, as the tools do */
        sw_joint_world *w = NULL;
        sw_fk_bvh(&bvh, &w);
        free(w);
        sw_up_detection up;
        sw_bvh_orient(&bvh, SW_UP_UNKNOWN, &up, &err);
        sw_bvh_change_up(&bvh, SW_UP_Y, SW_UP_Z, &err);
        sw_bvh_set_rotation_order(&bvh, SW_ORDER_XYZ, &err);
        sw_bvh_free(&bvh);
    }
    if (sw_bvh_read_memory(data, size, "fuzz", &lenient, &bvh, &err) == SW_OK) sw_bvh_free(&bvh);
    return 0;
}
