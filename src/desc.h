/* Private: the growth rule for the structs callers fill (docs/runtime.md, "ABI rules").
 *
 * Every such struct begins with `uint32_t size`: 0 stands for the struct's first layout (the
 * one of 0.2), any other value must be the sizeof of a layout this library knows. The library
 * reads only that many bytes of the caller's struct and zero-fills the rest of its own copy, so
 * a caller built against an older, shorter layout gets the defaults for the fields it does not
 * have, and a size it cannot have meant (garbage, a newer layout) is refused.
 *
 * When a field is appended to one of these structs, the struct's previous layout is kept here
 * as a frozen copy (sw__walk_desc_0_2, ...) and its sizeof becomes a known size: the sizes are
 * then right on every platform's padding. Until then the first layout is the current one.
 * sw_walk_desc has grown once (the feet's fields and events); the others have their first layout. */
#ifndef SW_DESC_H
#define SW_DESC_H

#include <stdint.h>
#include <string.h>

#include "slopewalk/slopewalk.h"

/* sw_walk_desc as 0.2 laid it out, before the feet's fields and `events` were appended: the
 * layout a size of 0 means; a caller built against it sets size to 0 or this struct's sizeof. */
typedef struct sw__walk_desc_0_2 {
    uint32_t size;
    const float *cycle;
    size_t channel_count;
    int frame_count;
    float frame_rate;
    float ground_speed;
    const sw_layout *layout;
    sw_allocator allocator;
} sw__walk_desc_0_2;

/* Copies the caller's struct `desc` (its layout sizes: `first` for size 0, and `current`) into
 * `out` (current bytes). Returns 0, leaving out untouched, for a size this library does not know. */
static inline int sw__desc_read(void *out, const void *desc, size_t first, size_t current) {
    uint32_t size;
    memcpy(&size, desc, sizeof size);
    size_t n = size == 0 ? first : (size_t)size;
    if (n == current) { /* the usual case: a copy of constant size, which the compiler inlines */
        memcpy(out, desc, current);
        return 1;
    }
    if (n != first) return 0;
    memset(out, 0, current);
    memcpy(out, desc, n);
    return 1;
}

/* The caller's struct itself when it has the current layout, else a copy in `local` (an older
 * layout, zero-filled), or NULL for a size this library does not know: for the per-frame job,
 * which is then read in place. */
static inline const void *sw__desc_view(const void *desc, void *local, size_t first, size_t current) {
    uint32_t size;
    memcpy(&size, desc, sizeof size);
    if ((size_t)size == current || (size == 0 && first == current)) return desc;
    return sw__desc_read(local, desc, first, current) ? local : NULL;
}

/* The same for a struct type: SW__DESC_READ(&copy, desc) with copy of desc's type. */
#define SW__DESC_READ(out, desc) sw__desc_read((out), (desc), sizeof *(out), sizeof *(out))

#endif
