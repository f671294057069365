// The encoder's options: one table, read by `edmc encode` (and `edmc-studio --encode`) for its
// flags, by edmc::api::EncodeOptions (include/edmc/encode.h) and by Python's edmc.encode. Each
// row names an option once (snake_case; the flag is --name with '-' for '_'), gives its value's
// kind, its default as the flag would spell it, its help and the setter that parses the flag's
// text into what the encoder takes. Every surface passes the option as that text, so the same
// text means the same settings everywhere.
//
// Adding an encoder option: one row in kRows (api/encode_options.cpp) and one
// X(...) line in EDMC_ENCODE_OPTIONS (include/edmc/encode.h); tests/codec/test_encode_options.cpp
// fails until the two agree, and tests/python checks `edmc encode --help` and edmc.encode too.
#pragma once

#include <string>
#include <vector>

#include "codec/core/progress.h"
#include "codec/core/status.h"
#include "codec/io/sequence.h"
#include "codec/settings.h"

namespace edmc {

// What the options set: the encoder's settings and, for a sequence read from disk, which frames
// and whose bounding box.
struct EncodeJob {
  EncoderSettings settings;
  FrameRange range;       // --frames
  std::string bbox_from;  // --bbox-from: a sequence whose box every bbox-relative step uses
};

struct EncoderOption {
  enum class Kind { kInt, kNumber, kText, kSwitch };
  // kSettings: the encoder's settings (studio too); kInput: which frames and box (encode only).
  enum class Scope { kSettings, kInput };
  const char* name;      // "patch_threshold": EncodeOptions' field, edmc.encode's keyword
  Kind kind;
  Scope scope;
  const char* metavar;   // the flag's value in --help ("N"); "" for a switch
  const char* fallback;  // the default, as the flag's text ("" for a switch: off)
  const char* help;
  // The flag's text (a switch: "") into the job; kUsage naming the flag on a bad value.
  Status (*apply)(const std::string& text, EncodeJob* job);

  std::string flag() const;  // "--patch-threshold"
};

const std::vector<EncoderOption>& EncoderOptions();
// The row named `name` ("node_seed"), or nullptr.
const EncoderOption* FindEncoderOption(const std::string& name);

// The bounding box of a whole sequence (--bbox-from), read a frame at a time (nothing is held).
Expected<Aabb> SequenceBoundingBox(const std::string& input, Progress* progress);

}  // namespace edmc
