// Structure-aware repair of a mutated .edm, for the stream fuzzer: a plain byte mutation almost
// always breaks a chunk CRC, and the reader then stops before any payload decoder. Reseal keeps
// the mutated payloads and rebuilds what the container checks around them: the file header,
// every chunk's length and CRC, frame indices, the header's frame count and vertex total, the
// GoF index (counts and offsets) and the END chunk. What is left for the reader to refuse is
// the payloads themselves: node sets, tables, R/T, residuals, Draco bytes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace edmc::fuzz {

std::vector<uint8_t> Reseal(const uint8_t* data, size_t size);

}  // namespace edmc::fuzz
