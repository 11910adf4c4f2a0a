/* libFuzzer target: the runtime's model loader on arbitrary bytes. The CRC would stop almost
 * every mutation at the checksum, so the target also recomputes it (the "fix the CRC" half of
 * the inputs), reaching the section parser with any payload. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "crc32.h"
#include "slopewalk/slopewalk.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    sw_model *model;
    if (sw_model_load_memory(data, size, NULL, &model) == SW_OK) sw_model_destroy(model);
    if (size < 40) return 0;
    unsigned char *copy = malloc(size);
    memcpy(copy, data, size);
    uint32_t crc = sw__crc32(0, copy + 40, size - 40);
    copy[32] = (unsigned char)crc;
    copy[33] = (unsigned char)(crc >> 8);
    copy[34] = (unsigned char)(crc >> 16);
    copy[35] = (unsigned char)(crc >> 24);
    if (sw_model_load_memory(copy, size, NULL, &model) == SW_OK) {
        /* a model that loads must bind and play without faults */
        sw_model_info info;
        sw_model_get_info(model, &info);
        int n = 24, c = info.channel_count;
        float *cycle = calloc((size_t)n * (size_t)c, sizeof *cycle);
        float *pose = calloc((size_t)c, sizeof *pose);
        for (int i = 0; i < n * c; i++) cycle[i] = (float)(i % 17) - 8.0f;
        sw_walk_desc bind = {0};
        bind.cycle = cycle;
        bind.channel_count = (size_t)c;
        bind.frame_count = n;
        bind.frame_rate = 30.0f;
        sw_character_desc desc = {0};
        desc.bind = &bind;
        sw_character *ch;
        if (sw_character_create(model, &desc, &ch) == SW_OK) {
            for (int f = 0; f < 8; f++) {
                sw_character_update(ch, 0.05f, (float)(f * 7 - 20));
                sw_character_pose(ch, pose, (size_t)c);
            }
            sw_character_destroy(ch);
        }
        free(cycle);
        free(pose);
        sw_model_destroy(model);
    }
    free(copy);
    return 0;
}
