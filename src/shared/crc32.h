/* Private: the CRC-32 of model files, shared by the runtime's loader and the offline writer. */
#ifndef SW_CRC32_H
#define SW_CRC32_H

#include <stddef.h>
#include <stdint.h>

/* CRC-32 (IEEE 802.3, zlib's polynomial) of size bytes, continuing from crc (start with 0). */
uint32_t sw__crc32(uint32_t crc, const void *data, size_t size);

#endif
