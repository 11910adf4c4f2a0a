/* Result names and the version string. */
#include "slopewalk/slopewalk.h"

#define SW_STR2(x) #x
#define SW_STR(x) SW_STR2(x)

const char *sw_result_string(sw_result result) {
    switch (result) {
    case SW_OK: return "SW_OK: success";
    case SW_ERROR_INVALID_ARGUMENT: return "SW_ERROR_INVALID_ARGUMENT: invalid argument";
    case SW_ERROR_OUT_OF_MEMORY: return "SW_ERROR_OUT_OF_MEMORY: out of memory";
    case SW_ERROR_IO: return "SW_ERROR_IO: input/output error";
    case SW_ERROR_FILE_TOO_LARGE: return "SW_ERROR_FILE_TOO_LARGE: input larger than the cap";
    case SW_ERROR_EMPTY_INPUT: return "SW_ERROR_EMPTY_INPUT: empty input";
    case SW_ERROR_NOT_BVH: return "SW_ERROR_NOT_BVH: not a BVH file";
    case SW_ERROR_BINARY_DATA: return "SW_ERROR_BINARY_DATA: binary data in a text file";
    case SW_ERROR_SYNTAX: return "SW_ERROR_SYNTAX: unexpected token";
    case SW_ERROR_BAD_CHANNEL: return "SW_ERROR_BAD_CHANNEL: bad channel list";
    case SW_ERROR_BAD_NUMBER: return "SW_ERROR_BAD_NUMBER: bad or non-finite number";
    case SW_ERROR_FRAME_MISMATCH: return "SW_ERROR_FRAME_MISMATCH: frame data does not match the header";
    case SW_ERROR_BAD_FRAME_TIME: return "SW_ERROR_BAD_FRAME_TIME: bad frame time";
    case SW_ERROR_DUPLICATE_NAME: return "SW_ERROR_DUPLICATE_NAME: duplicate joint name";
    case SW_ERROR_LIMIT_EXCEEDED: return "SW_ERROR_LIMIT_EXCEEDED: count over a hard cap";
    case SW_ERROR_TRUNCATED: return "SW_ERROR_TRUNCATED: the data ends early";
    case SW_ERROR_BAD_MAGIC: return "SW_ERROR_BAD_MAGIC: not a slopewalk model";
    case SW_ERROR_VERSION_TOO_OLD: return "SW_ERROR_VERSION_TOO_OLD: model format too old";
    case SW_ERROR_VERSION_TOO_NEW: return "SW_ERROR_VERSION_TOO_NEW: model format newer than this library";
    case SW_ERROR_BAD_HEADER: return "SW_ERROR_BAD_HEADER: bad model header";
    case SW_ERROR_CHECKSUM_MISMATCH: return "SW_ERROR_CHECKSUM_MISMATCH: the model's checksum does not match";
    case SW_ERROR_BAD_SECTION: return "SW_ERROR_BAD_SECTION: bad model section";
    case SW_ERROR_MISSING_SECTION: return "SW_ERROR_MISSING_SECTION: a required model section is missing";
    case SW_ERROR_NON_FINITE: return "SW_ERROR_NON_FINITE: a number is not finite";
    case SW_ERROR_INDEX_OUT_OF_RANGE: return "SW_ERROR_INDEX_OUT_OF_RANGE: an index is out of range";
    case SW_ERROR_GAIT_EVENTS: return "SW_ERROR_GAIT_EVENTS: the cycle's gait events are missing or out of order";
    case SW_RESULT_COUNT_: break;
    }
    return "SW_ERROR_UNKNOWN: unknown result code";
}

const char *sw_version_string(void) {
    return SW_STR(SW_VERSION_MAJOR) "." SW_STR(SW_VERSION_MINOR) "." SW_STR(SW_VERSION_PATCH);
}
