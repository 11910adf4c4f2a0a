/* Private: the runtime's allocation helpers (every block goes through an sw_allocator). */
#ifndef SW_ALLOCATOR_H
#define SW_ALLOCATOR_H

#include <stddef.h>

#include "slopewalk/slopewalk.h"

/* The desc's allocator, or malloc/free when it is zeroed (callers reject half an allocator). */
sw_allocator sw__allocator_or_default(sw_allocator a);

/* n rounded up to 16: the pieces of one block stay aligned for any type (and cglm's vec4). */
static inline size_t sw__align16(size_t n) { return (n + 15u) & ~(size_t)15u; }

#endif
