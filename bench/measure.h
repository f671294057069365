// One encode + decode + evaluation, the unit every edmc-bench table is made of.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "bench/bench.h"
#include "codec/decoder.h"
#include "codec/encoder.h"
#include "codec/io/sequence.h"
#include "codec/metrics/evaluation.h"

namespace edmc::bench {

struct Measured {
  EncodeResult enc;
  DecodeResult dec;
  SequenceEvaluation eval;  // the decoded frames against the source, with the stream's rate
  double encode_seconds = 0;
};

// Encodes `source` with `s` in memory, decodes the bytes, evaluates (METRO, method.md 8).
Expected<Measured> EncodeDecodeEvaluate(const std::vector<Mesh>& source, const EncoderSettings& s);

// Mean over P-frames of the encoder's and decoder's time per frame, in ms.
double MeanPFrameMs(const std::vector<EncodedFrame>& frames);
double MeanPFrameMs(const std::vector<ReconstructedFrame>& frames);

// The calling thread's CPU time, seconds (steadier than wall time on a shared machine).
double ThreadSeconds();
// The median (the mean of the middle two for an even count); 0 for none.
double Median(std::vector<double> v);

// A report over o.sequences: `intro`, then `section(name, sequence)` for the first o.frames frames
// of each; "`what`: <error>" alone when one does not load.
std::string PerSequence(const Options& o, const std::string& what, std::string intro,
                        const std::function<std::string(const std::string& name, const Sequence& seq)>& section);

}  // namespace edmc::bench
