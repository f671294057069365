// CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320), as in zlib and PNG.
#pragma once

#include <cstddef>
#include <cstdint>

namespace edmc {

// Continue a running CRC: Crc32(b, nb, Crc32(a, na)) == Crc32 of a followed by b.
uint32_t Crc32(const void* data, size_t size, uint32_t crc = 0);

}  // namespace edmc
