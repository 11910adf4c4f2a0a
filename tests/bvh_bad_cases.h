/* The malformed BVH fixtures in tests/data/bad/, one row each: what reading it must give. */
#ifndef SW_TEST_BVH_BAD_CASES_H
#define SW_TEST_BVH_BAD_CASES_H

#include "slopewalk/slopewalk_offline.h"

typedef struct sw_test_bad_bvh {
    const char *fixture; /* tests/data/bad/<fixture>.bvh */
    sw_result result;
    int line;           /* 0: no position (the input has no content) */
    const char *phrase; /* must occur in the message */
} sw_test_bad_bvh;

extern const sw_test_bad_bvh sw_test_bad_bvh_cases[];
extern const int sw_test_bad_bvh_count;

#endif
