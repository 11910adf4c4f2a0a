/* The default allocator: malloc and free. */
#include <stdlib.h>

#include "allocator.h"

static void *default_alloc(size_t size, void *user) {
    (void)user;
    return malloc(size);
}

static void default_free(void *ptr, void *user) {
    (void)user;
    free(ptr);
}

sw_allocator sw__allocator_or_default(sw_allocator a) {
    if (!a.alloc) {
        a.alloc = default_alloc;
        a.free = default_free;
    }
    return a;
}
