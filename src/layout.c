/* The layout check: is a cycle laid out as the model's skeleton? Done before a binding reads
 * a single value of the cycle, so a wrong buffer is refused instead of over-read. */
#include <stdio.h>
#include <string.h>

#include "desc.h"
#include "model_internal.h"

static const char *channel_name(long type) {
    static const char *const names[6] = {"Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"};
    return type >= 0 && type < 6 ? names[type] : "?";
}

/* Records a difference (out may be NULL: the caller wants the verdict only). */
static sw_result differ(sw_layout_mismatch *out, sw_layout_difference what, int joint, int channel, long given,
                        long expected) {
    if (out) {
        out->difference = what;
        out->joint = joint;
        out->channel = channel;
        out->given = given;
        out->expected = expected;
    }
    return SW_ERROR_LAYOUT_MISMATCH;
}

sw_result sw__layout_compare(const sw_model *model, size_t channel_count, const sw_layout *layout,
                             sw_layout_mismatch *out) {
    const int J = model->info.joint_count, C = model->info.channel_count;
    if (layout) {
        /* Only as many joints as both sides have; counts are compared after the joints, so
         * the message names the first joint that differs rather than a bare count. */
        size_t given_joints = layout->joint_count;
        int joints = given_joints < (size_t)J ? (int)given_joints : J;
        if (!layout->joint_names && !layout->joint_parents && !layout->joint_channel_counts) joints = 0;
        int typed = layout->channel_types ? J : 0; /* channel types are checked on the model's joints */
        for (int j = 0; j < (joints > typed ? joints : typed); j++) {
            const sw_model_joint *mj = &model->joints[j];
            if (j < joints) {
                if (layout->joint_names) {
                    const char *name = layout->joint_names[j];
                    if (!name) return SW_ERROR_INVALID_ARGUMENT;
                    /* model names are at most 63 characters, so 64 compares them whole */
                    if (strncmp(name, mj->name, 64) != 0) return differ(out, SW_LAYOUT_JOINT_NAME, j, -1, 0, 0);
                }
                if (layout->joint_parents && layout->joint_parents[j] != mj->parent)
                    return differ(out, SW_LAYOUT_JOINT_PARENT, j, -1, layout->joint_parents[j], mj->parent);
                if (layout->joint_channel_counts && layout->joint_channel_counts[j] != mj->channel_count)
                    return differ(out, SW_LAYOUT_JOINT_CHANNEL_COUNT, j, -1, layout->joint_channel_counts[j],
                                  mj->channel_count);
            }
            if (j < typed)
                for (int k = 0; k < mj->channel_count; k++) {
                    size_t c = (size_t)mj->first_channel + (size_t)k;
                    if (c >= channel_count) break; /* the channel count differs: said below */
                    if (layout->channel_types[c] != mj->channels[k])
                        return differ(out, SW_LAYOUT_CHANNEL_TYPE, j, (int)c, layout->channel_types[c], mj->channels[k]);
                }
        }
        if (joints > 0 && given_joints != (size_t)J)
            return differ(out, SW_LAYOUT_JOINT_COUNT, -1, -1, (long)(given_joints > 1000000 ? 1000000 : given_joints), J);
    }
    if (channel_count != (size_t)C)
        return differ(out, SW_LAYOUT_CHANNEL_COUNT, -1, -1, (long)(channel_count > 1000000000 ? 1000000000 : channel_count), C);
    return SW_OK;
}

/* The sentence for a difference found above. */
static void describe(const sw_model *model, const sw_layout *layout, sw_layout_mismatch *m) {
    const int j = m->joint;
    const char *mine = j >= 0 ? model->joints[j].name : "";
    switch (m->difference) {
    case SW_LAYOUT_JOINT_NAME:
        snprintf(m->message, sizeof m->message, "joint %d is named '%.63s', the model's '%s'", j,
                 layout->joint_names[j], mine);
        break;
    case SW_LAYOUT_JOINT_PARENT:
        snprintf(m->message, sizeof m->message, "joint %d ('%s') has parent %ld, the model's has parent %ld", j, mine,
                 m->given, m->expected);
        break;
    case SW_LAYOUT_JOINT_CHANNEL_COUNT:
        snprintf(m->message, sizeof m->message, "joint %d ('%s') has %ld channels, the model's has %ld", j, mine,
                 m->given, m->expected);
        break;
    case SW_LAYOUT_CHANNEL_TYPE:
        snprintf(m->message, sizeof m->message,
                 "channel %d (joint %d '%s', its channel %d) is %s, the model's is %s", m->channel, j, mine,
                 m->channel - model->joints[j].first_channel, channel_name(m->given), channel_name(m->expected));
        break;
    case SW_LAYOUT_JOINT_COUNT:
        snprintf(m->message, sizeof m->message, "the cycle has %ld joints, the model %ld", m->given, m->expected);
        break;
    case SW_LAYOUT_CHANNEL_COUNT:
        snprintf(m->message, sizeof m->message, "the cycle has %ld channels per frame, the model %ld", m->given,
                 m->expected);
        break;
    default:
        snprintf(m->message, sizeof m->message, "the layouts agree");
        break;
    }
}

sw_result sw_model_check_layout(const sw_model *model, size_t channel_count, const sw_layout *layout,
                                sw_layout_mismatch *out) {
    if (out) {
        memset(out, 0, sizeof *out);
        out->joint = out->channel = -1;
    }
    if (!model) return SW_ERROR_INVALID_ARGUMENT;
    sw_layout copy;
    if (layout && !SW__DESC_READ(&copy, layout)) return SW_ERROR_INVALID_ARGUMENT;
    sw_result r = sw__layout_compare(model, channel_count, layout ? &copy : NULL, out);
    if (out && r != SW_ERROR_INVALID_ARGUMENT) describe(model, layout ? &copy : NULL, out);
    return r;
}
