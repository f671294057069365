// The encoder's flags, shared by `edmc encode` and `edmc-studio --encode` so both read the same
// options into the same EncoderSettings. Both come from the one option table (api/encode_options.h)
// that the C++ API and Python's edmc.encode read too: a new option is a row there, not here.
#pragma once

#include <vector>

#include "app/common/args.h"
#include "codec/settings.h"

namespace edmc::cli {

// The flags of the settings (--gof, --qp, ...), in the table's order.
std::vector<FlagSpec> EncoderFlagSpecs();
// The flags of the input, `edmc encode` only: --frames, --bbox-from.
std::vector<FlagSpec> EncoderInputFlagSpecs();
// Reads the settings flags of `args` into `settings` (defaults kept where a flag is absent).
Status ApplyEncoderFlags(const Args& args, EncoderSettings* settings);

}  // namespace edmc::cli
