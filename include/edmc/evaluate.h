// edmc public API: distortion and rate of a decoded sequence against its source, the figures
// `edmc eval` prints (README.md names every field; the JSON keys are these member names):
// METRO surface distances in both directions (source_to_decoded shows missing surface,
// decoded_to_source surface that should not be there), the paper's sequence RMSE, Hausdorff,
// bpvf, and with `mpeg` MPEG's D1/D2 MSE and PSNR on V-DMC's grid sampling (docs/results.md,
// "Issue 18: MPEG D1/D2 PSNR": D1 on random samples of the same meshes reads 2-17 dB
// differently, D2 agrees; so every D1 edmc reports is the grid's).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "edmc/export.h"
#include "edmc/frame.h"
#include "edmc/status.h"

namespace edmc::api {

struct EvalOptions {
  int samples = 10;               // --samples: METRO surface samples per face
  bool mpeg = false;              // --mpeg: D1/D2 on grid-sampled point clouds
  std::string peak = "side";      // --peak: "side" (the source box's largest side, V-DMC), "diag", or a number
  int mpeg_grid = 1024;           // --mpeg-grid
  int64_t first = 0, end = -1;    // --frames A:B of the source; unset (0, -1) = all, or all the stream holds
  int threads = 0;
};

struct FrameReport {
  uint32_t frame = 0;
  char type = '-';                 // 'I', 'P', or '-' when the decoded side is not a stream
  uint64_t bits = 0;
  uint32_t vertices = 0, decoded_vertices = 0;
  double rms_source_to_decoded = 0, rms_decoded_to_source = 0, rms_sym = 0, hausdorff = 0;
  // With mpeg:
  uint64_t source_points = 0, decoded_points = 0;
  double d1_mse_source_to_decoded = 0, d1_mse_decoded_to_source = 0, d1_mse = 0, d1_psnr = 0;
  double d2_mse_source_to_decoded = 0, d2_mse_decoded_to_source = 0, d2_mse = 0, d2_psnr = 0;
};

struct Evaluation {
  uint64_t frames = 0, source_vertices = 0, bits = 0;
  double bpvf = 0, diag = 0, rmse_seq = 0, rmse_seq_over_diag = 0, hausdorff = 0, hausdorff_over_diag = 0;
  bool mpeg = false;  // the fields below are set
  double peak = 0;
  int grid_size = 0;
  double d1_psnr = 0, d2_psnr = 0, d1_mse = 0, d2_mse = 0;  // means over frames
  std::vector<FrameReport> per_frame;
};

// SOURCE a sequence (ReadFrames' INPUT); DECODED a sequence or an .edm file, as `edmc eval`.
EDMC_API Result<Evaluation> Evaluate(const std::string& source, const std::string& decoded,
                                     const EvalOptions& options = {}, Progress* progress = nullptr);
// Frames in memory (validated and cleaned as ReadFrames does), frame t against frame t.
EDMC_API Result<Evaluation> Evaluate(const std::vector<Frame>& source, const std::vector<Frame>& decoded,
                                     const EvalOptions& options = {}, Progress* progress = nullptr);
// Frames in memory on one side, a path on the other (for DECODED, a sequence or an .edm file).
EDMC_API Result<Evaluation> Evaluate(const std::vector<Frame>& source, const std::string& decoded,
                                     const EvalOptions& options = {}, Progress* progress = nullptr);
EDMC_API Result<Evaluation> Evaluate(const std::string& source, const std::vector<Frame>& decoded,
                                     const EvalOptions& options = {}, Progress* progress = nullptr);
// A stream in memory against its source: every frame it holds, decoded one GoF at a time.
EDMC_API Result<Evaluation> EvaluateStream(const std::vector<Frame>& source, const std::vector<uint8_t>& stream,
                                           const EvalOptions& options = {}, Progress* progress = nullptr);
EDMC_API Result<Evaluation> EvaluateStream(const std::string& source, const std::vector<uint8_t>& stream,
                                           const EvalOptions& options = {}, Progress* progress = nullptr);

}  // namespace edmc::api
