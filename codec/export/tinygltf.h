// tinygltf (Debian libtinygltf-dev, header-only here) with what edmc needs of it: writing .glb
// from memory. Images are never read or written, so stb is not used; JSON is nlohmann's.
// Every file that includes tiny_gltf.h goes through this one, so the options agree.
#pragma once

#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>
