/* Private: the runtime's allocation helpers (every block goes through an sw_allocator). */
#ifndef SW_ALLOCATOR_H
#define SW_ALLOCATOR_H

#include <stddef.h>

#include "slopewalk/slopewalk.h"

/* The desc's allocator, or malloc/free when it is zeroed (callers reject half an allocator). */
sw_allocator sw__allocator_or_default(sw_allocator a);

/* n rounded up to 16: the pieces of one block stay aligned for any type (and cglm's vec4). */
static inline size_t sw__align16(size_t n) { return (n + 15u) & ~(size_t)15u; }

/* One block in 16-byte aligned pieces. An object's layout function takes its pieces in order
 * once with base NULL, to measure (size is then the block's size and every piece NULL), and
 * once with the allocated block, to carve it: the same code for both, so they cannot drift. */
typedef struct sw__layout {
    unsigned char *base;
    size_t size; /* bytes taken so far */
} sw__layout;

static inline void *sw__layout_take(sw__layout *l, size_t bytes) {
    size_t at = l->size;
    l->size += sw__align16(bytes);
    return l->base ? l->base + at : NULL;
}

#endif
