/* The fuzz targets' input as a stream of choices: each take() consumes a byte, and once the
 * input runs out every choice takes its default, so a short input still makes a whole case. */
#ifndef SW_FUZZ_INPUT_H
#define SW_FUZZ_INPUT_H

#include <stddef.h>
#include <stdint.h>

typedef struct bytes_in {
    const uint8_t *p;
    size_t n;
} bytes_in;

static inline int take(bytes_in *in, int dflt) {
    if (!in->n) return dflt;
    in->n--;
    return *in->p++;
}

#endif
