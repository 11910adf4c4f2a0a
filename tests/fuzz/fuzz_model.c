/* libFuzzer target: the runtime's model loader on arbitrary bytes. The CRC would stop almost
 * every mutation at the checksum, so the target also recomputes it (the "fix the CRC" half of
 * the inputs), reaching the section parser with any payload. Checked, beyond memory safety
 * (abort is a finding):
 * - the offline check (sw_model_check_memory) gives the loader's result, and a sentence when
 *   it refuses;
 * - a model that loads binds and plays, at the largest extrapolation and at slopes up to
 *   +-1e30, with every pose channel, quaternion and additive output finite (the runtime's
 *   promise, whatever model it accepted). */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "crc32.h"
#include "slopewalk/slopewalk_offline.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define FAIL(...)                               \
    do {                                        \
        fprintf(stderr, "model: " __VA_ARGS__); \
        fputc('\n', stderr);                    \
        abort();                                \
    } while (0)

static int finite_all(const float *v, size_t n) {
    for (size_t i = 0; i < n; i++)
        if (!isfinite(v[i])) return 0;
    return 1;
}

/* Loads the bytes; the offline check must agree with the loader. */
static sw_model *load(const uint8_t *data, size_t size) {
    sw_model *model = NULL;
    sw_result r = sw_model_load_memory(data, size, NULL, &model);
    sw_error err;
    sw_result checked = sw_model_check_memory(data, size, "fuzz", &err);
    if (checked != r && r != SW_ERROR_OUT_OF_MEMORY)
        FAIL("the loader says %s, the check %s", sw_result_string(r), sw_result_string(checked));
    if (r != SW_OK && !err.message[0]) FAIL("a refusal without a sentence");
    return model;
}

static void play(const sw_model *model) {
    sw_model_info info;
    sw_model_get_info(model, &info);
    const size_t n = 24, c = (size_t)info.channel_count, j = (size_t)info.joint_count;
    float *cycle = calloc(n * c, sizeof *cycle), *pose = calloc(c, sizeof *pose), *q = calloc(4 * j, sizeof *q);
    for (size_t i = 0; i < n * c; i++) cycle[i] = (float)(i % 17) - 8.0f;
    sw_walk_desc bind = {0};
    bind.cycle = cycle;
    bind.channel_count = c;
    bind.frame_count = (int)n;
    bind.frame_rate = 30.0f;
    static const float slopes[] = {-20.0f, 7.0f, 29.0f, 1e30f, -1e30f, 3e38f, -0.5f, 1e6f};
    for (int extrapolate = 0; extrapolate < 2; extrapolate++) {
        sw_character_desc desc = {0};
        desc.bind = &bind;
        desc.extrapolation = extrapolate ? 100.0f : 0.0f;
        desc.limits = extrapolate;
        sw_character *ch;
        if (sw_character_create(model, &desc, &ch) != SW_OK) continue;
        for (int f = 0; f < 8; f++) {
            float root[3];
            sw_character_update(ch, 0.05f, slopes[f]);
            sw_character_pose(ch, pose, c);
            if (!finite_all(pose, c)) FAIL("a pose channel is not finite at slope %g", (double)slopes[f]);
            sw_character_pose_quat(ch, q, 4 * j, root);
            if (!finite_all(q, 4 * j) || !finite_all(root, 3)) FAIL("a quaternion is not finite");
            sw_character_pose_additive(ch, SW_ADDITIVE_PRE_MULTIPLY, q, 4 * j, root);
            if (!finite_all(q, 4 * j) || !finite_all(root, 3)) FAIL("an additive output is not finite");
        }
        sw_character_destroy(ch);
    }
    free(cycle);
    free(pose);
    free(q);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    sw_model *model = load(data, size);
    sw_model_destroy(model);
    if (size < 40) return 0;
    unsigned char *copy = malloc(size);
    memcpy(copy, data, size);
    uint32_t crc = sw__crc32(0, copy + 40, size - 40);
    copy[32] = (unsigned char)crc;
    copy[33] = (unsigned char)(crc >> 8);
    copy[34] = (unsigned char)(crc >> 16);
    copy[35] = (unsigned char)(crc >> 24);
    model = load(copy, size);
    if (model) {
        play(model);
        sw_model_destroy(model);
    }
    free(copy);
    return 0;
}
