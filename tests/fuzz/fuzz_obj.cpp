// libFuzzer: the OBJ reader (codec/io/obj.cpp), from memory.
#include <string_view>

#include "codec/io/mesh_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  (void)edmc::DecodeObj(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.obj");
  return 0;
}
