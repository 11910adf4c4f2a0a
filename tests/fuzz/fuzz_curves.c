/* libFuzzer target: the per-person gait-curves reader (and its JSON reader) on arbitrary bytes;
 * a file that reads is made into a walk (scripts/fuzz.sh runs it). */
#include <stddef.h>
#include <stdint.h>

#include "slopewalk/slopewalk_offline.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    sw_gait_curves c;
    sw_error err;
    if (sw_gait_curves_read_memory(data, size, "fuzz", &c, &err) == SW_OK) {
        sw_curves_walk_desc d = {0};
        d.duration_s = 1;
        d.fps = 30;
        sw_bvh b;
        if (sw_gen_curves_walk(&c, 0, SW_RAMP_INCLINE, &d, &b, NULL) == SW_OK) sw_bvh_free(&b);
        sw_gait_curves_free(&c);
    }
    return 0;
}
