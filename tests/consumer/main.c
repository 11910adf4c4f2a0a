/* A tiny engine-side program built against an INSTALLED slopewalk, once through CMake's
 * find_package and once through pkg-config: load a model, bind a walk, play a few frames. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <slopewalk/slopewalk.h>

int main(int argc, char **argv) {
    if (argc != 2) {
        fprintf(stderr, "usage: consumer MODEL.swm\n");
        return 2;
    }
    sw_model *model;
    sw_result r = sw_model_load_file(argv[1], NULL, &model);
    if (r != SW_OK) {
        fprintf(stderr, "consumer: %s\n", sw_result_string(r));
        return 1;
    }
    sw_model_info info;
    sw_model_get_info(model, &info);
    enum { N = 24 };
    int C = info.channel_count;
    float *cycle = malloc((size_t)N * (size_t)C * sizeof *cycle), *pose = malloc((size_t)C * sizeof *pose);
    for (int f = 0; f < N; f++)
        for (int c = 0; c < C; c++) cycle[f * C + c] = 20.0f * sinf(6.2831853f * (float)f / (N - 1) + (float)c);
    sw_walk_desc bind = {0};
    bind.cycle = cycle;
    bind.channel_count = (size_t)C;
    bind.frame_count = N;
    bind.frame_rate = 24.0f;
    sw_character_desc desc = {0};
    desc.bind = &bind;
    sw_character *ch;
    r = sw_character_create(model, &desc, &ch);
    if (r != SW_OK) {
        fprintf(stderr, "consumer: %s\n", sw_result_string(r));
        return 1;
    }
    for (int frame = 0; frame < 10; frame++) {
        sw_character_update(ch, 1.0f / 60.0f, 10.0f);
        sw_character_pose(ch, pose, (size_t)C);
    }
    sw_character_state state;
    sw_character_get_state(ch, &state);
    printf("consumer: slopewalk %s (library %d, header %d), %d channels, phase %.3f, cycle %.3f s\n",
           sw_version_string(), sw_version(), SW_VERSION, C, state.phase, state.cycle_duration);
    sw_character_destroy(ch);
    sw_model_destroy(model);
    free(cycle);
    free(pose);
    return state.cycle_duration > 0.0f && sw_version() == SW_VERSION ? 0 : 1;
}
