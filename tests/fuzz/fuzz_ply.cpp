// libFuzzer: the PLY reader (codec/io/ply.cpp, ascii and binary), from memory.
#include "codec/io/mesh_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  (void)edmc::DecodePly(data, size, "fuzz.ply");
  return 0;
}
