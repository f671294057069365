// edmc public API, all of it: #include <edmc/edmc.h> and link edmc::codec (CMake) or
// `pkg-config --libs edmc`. The API is a thin facade over the codec (encode, decode, evaluate,
// export); nothing of the codec's internal headers is installed, so they may change between releases
// while this API and the libedmc_codec.so ABI (SOVERSION) stay. docs/python.md shows the same
// API from Python.
#pragma once

#include "edmc/decode.h"
#include "edmc/encode.h"
#include "edmc/evaluate.h"
#include "edmc/export.h"
#include "edmc/export_frames.h"
#include "edmc/frame.h"
#include "edmc/status.h"
#include "edmc/version.h"

namespace edmc::api {

// The library's version, "MAJOR.MINOR.PATCH" (EDMC_VERSION_STRING is the headers').
EDMC_API const char* Version();

}  // namespace edmc::api
