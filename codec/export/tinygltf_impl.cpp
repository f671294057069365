// The one compilation unit that holds tinygltf's implementation (its README.Debian: define
// TINYGLTF_IMPLEMENTATION in exactly one .cpp). Compiled into edmc_codec, so neither the library
// nor its consumers link Debian's libtinygltf.so; its symbols stay hidden like the codec's.
#define TINYGLTF_IMPLEMENTATION
#include "codec/export/tinygltf.h"
