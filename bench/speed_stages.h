// edmc-bench speed, the stage table: where an encoded P-frame's time goes (EncodedFrame::stages),
// beside draco_encoder and draco_decoder on the same frames, timed in the same run.
#pragma once

#include <string>
#include <vector>

#include "bench/bench.h"

namespace edmc::bench {

// `frames` are the files of the sequence in `dir`; `tmp` a scratch folder for Draco's outputs.
std::string StageReport(const Options& o, const std::string& dir, const std::vector<std::string>& frames,
                        const std::string& tmp);

}  // namespace edmc::bench
