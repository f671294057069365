// edmc public API: symbol visibility. The library is built with every symbol hidden
// (-fvisibility=hidden); only what is marked EDMC_API is exported from libedmc_codec.so, so the
// codec's internals (codec/) cannot be linked against and may change without breaking callers.
#pragma once

#if defined(__GNUC__) || defined(__clang__)
#define EDMC_API __attribute__((visibility("default")))
#else
#define EDMC_API
#endif
