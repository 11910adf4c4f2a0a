/* Result names and the version. */
#include "slopewalk/slopewalk.h"

#define SW_STR2(x) #x
#define SW_STR(x) SW_STR2(x)

/* Every code by value, the offline library's (5 to 13) included, so that a tool needs one
 * naming function. A table rather than a switch: the offline codes are not members of the
 * runtime's enum. */
static const struct {
    int code;
    const char *name;
} names[] = {
    {SW_OK, "SW_OK: success"},
    {SW_ERROR_INVALID_ARGUMENT, "SW_ERROR_INVALID_ARGUMENT: invalid argument"},
    {SW_ERROR_OUT_OF_MEMORY, "SW_ERROR_OUT_OF_MEMORY: out of memory"},
    {SW_ERROR_IO, "SW_ERROR_IO: input/output error"},
    {SW_ERROR_FILE_TOO_LARGE, "SW_ERROR_FILE_TOO_LARGE: input larger than the cap"},
    {5, "SW_ERROR_EMPTY_INPUT: empty input"},
    {6, "SW_ERROR_NOT_BVH: not a BVH file"},
    {7, "SW_ERROR_BINARY_DATA: binary data in a text file"},
    {8, "SW_ERROR_SYNTAX: unexpected token"},
    {9, "SW_ERROR_BAD_CHANNEL: bad channel list"},
    {10, "SW_ERROR_BAD_NUMBER: bad or non-finite number"},
    {11, "SW_ERROR_FRAME_MISMATCH: frame data does not match the header"},
    {12, "SW_ERROR_BAD_FRAME_TIME: bad frame time"},
    {13, "SW_ERROR_DUPLICATE_NAME: duplicate joint name"},
    {SW_ERROR_LIMIT_EXCEEDED, "SW_ERROR_LIMIT_EXCEEDED: count over a hard cap"},
    {SW_ERROR_TRUNCATED, "SW_ERROR_TRUNCATED: the data ends early"},
    {SW_ERROR_BAD_MAGIC, "SW_ERROR_BAD_MAGIC: not a slopewalk model"},
    {SW_ERROR_VERSION_TOO_OLD, "SW_ERROR_VERSION_TOO_OLD: model format too old"},
    {SW_ERROR_VERSION_TOO_NEW, "SW_ERROR_VERSION_TOO_NEW: model format newer than this library"},
    {SW_ERROR_BAD_HEADER, "SW_ERROR_BAD_HEADER: bad model header"},
    {SW_ERROR_CHECKSUM_MISMATCH, "SW_ERROR_CHECKSUM_MISMATCH: the model's checksum does not match"},
    {SW_ERROR_BAD_SECTION, "SW_ERROR_BAD_SECTION: bad model section"},
    {SW_ERROR_MISSING_SECTION, "SW_ERROR_MISSING_SECTION: a required model section is missing"},
    {SW_ERROR_NON_FINITE, "SW_ERROR_NON_FINITE: a number is not finite"},
    {SW_ERROR_INDEX_OUT_OF_RANGE, "SW_ERROR_INDEX_OUT_OF_RANGE: an index is out of range"},
    {SW_ERROR_LAYOUT_MISMATCH, "SW_ERROR_LAYOUT_MISMATCH: the cycle's channel layout is not the model's"},
    {SW_ERROR_BUFFER_TOO_SMALL, "SW_ERROR_BUFFER_TOO_SMALL: an output buffer is too small"},
    {SW_ERROR_GAIT_EVENTS, "SW_ERROR_GAIT_EVENTS: the cycle's gait events are missing or out of order"},
};

const char *sw_result_string(sw_result result) {
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        if (names[i].code == (int)result) return names[i].name;
    return "SW_ERROR_UNKNOWN: unknown result code";
}

int sw_version(void) { return SW_VERSION; }

const char *sw_version_string(void) {
    return SW_STR(SW_VERSION_MAJOR) "." SW_STR(SW_VERSION_MINOR) "." SW_STR(SW_VERSION_PATCH);
}
