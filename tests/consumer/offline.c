/* An engine's tool built against the offline library: a generated level walk (as a BVH in
 * memory) turned into the level cycle the runtime binds, the way a tool prepares a clip. */
#include <stdio.h>

#include <slopewalk/slopewalk_offline.h>

int main(void) {
    sw_gen_desc desc = {0};
    desc.duration_s = 4.0;
    desc.fps = 60.0;
    sw_bvh walk;
    sw_result r = sw_gen_walk(&desc, 0, 0.0, &walk, NULL);
    if (r != SW_OK) {
        fprintf(stderr, "consumer_offline: %s\n", sw_result_string(r));
        return 1;
    }
    sw_level_cycle cycle;
    sw_error err;
    r = sw_level_cycle_from_bvh(&walk, NULL, 1.0, &cycle, &err);
    sw_bvh_free(&walk);
    if (r != SW_OK) {
        sw_error_print(&err, stderr);
        return 1;
    }
    printf("consumer_offline: slopewalk %s, a level cycle of %d frames x %d channels from %d in the clip\n",
           sw_version_string(), cycle.frame_count, cycle.channel_count, cycle.cycle_count);
    int ok = cycle.frame_count > 10 && cycle.channel_count == 66;
    sw_level_cycle_free(&cycle);
    return ok ? 0 : 1;
}
