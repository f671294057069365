// The encoder's flags, shared by `edmc encode` and `edmc-studio --encode` so both read the same
// options into the same EncoderSettings.
#pragma once

#include <vector>

#include "app/common/args.h"
#include "codec/settings.h"

namespace edmc::cli {

std::vector<FlagSpec> EncoderFlagSpecs();
// Reads the encoder flags of `args` into `settings` (defaults kept where a flag is absent).
Status ApplyEncoderFlags(const Args& args, EncoderSettings* settings);

}  // namespace edmc::cli
