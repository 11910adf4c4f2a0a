/* CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320), as zlib computes it. */
#include "crc32.h"

uint32_t sw__crc32(uint32_t crc, const void *data, size_t size) {
    /* Nibble-wise: two lookups in a constant 16-entry table per byte. A 256-entry table built
     * on first use would need a lock or invite a race; a load is not per frame, so this is
     * fast enough and has no shared state. */
    static const uint32_t nibble[16] = {
        0x00000000u, 0x1DB71064u, 0x3B6E20C8u, 0x26D930ACu, 0x76DC4190u, 0x6B6B51F4u,
        0x4DB26158u, 0x5005713Cu, 0xEDB88320u, 0xF00F9344u, 0xD6D6A3E8u, 0xCB61B38Cu,
        0x9B64C2B0u, 0x86D3D2D4u, 0xA00AE278u, 0xBDBDF21Cu};
    const unsigned char *p = data;
    crc = ~crc;
    for (size_t i = 0; i < size; i++) {
        crc ^= p[i];
        crc = (crc >> 4) ^ nibble[crc & 15u];
        crc = (crc >> 4) ^ nibble[crc & 15u];
    }
    return ~crc;
}
