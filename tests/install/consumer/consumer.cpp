// edmc_consumer INPUT OUT.edm OUTDIR: encodes INPUT with the default settings into OUT.edm,
// decodes it into OUTDIR/frame_0000.obj ... and evaluates its first frames, through the installed public API
// only. tests/install/run_consumer.cmake compares the files with `edmc encode` / `edmc decode`.
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <edmc/edmc.h>

namespace api = edmc::api;

static int Fail(const api::Status& s) {
  std::fprintf(stderr, "edmc_consumer: %s\n", s.message().c_str());
  return s.exit_code() ? s.exit_code() : 6;
}

int main(int argc, char** argv) {
  if (argc != 4) return std::fprintf(stderr, "usage: edmc_consumer INPUT OUT.edm OUTDIR\n"), 1;
  const std::string input = argv[1], out = argv[2], dir = argv[3];
  if (std::string(api::Version()) != EDMC_VERSION_STRING) return std::fprintf(stderr, "header/library mismatch\n"), 6;

  api::Result<api::Encoded> enc = api::EncodeSequence(input, {}, out, /*overwrite=*/true);
  if (!enc.ok()) return Fail(enc.status());
  api::Result<api::Decoder> dec = api::Decoder::OpenFile(out);
  if (!dec.ok()) return Fail(dec.status());
  size_t written = 0;
  api::Status s = dec->DecodeAll([&](api::DecodedFrame&& f) {
    char name[64];
    std::snprintf(name, sizeof name, "/frame_%04u.obj", f.facts.index);
    ++written;
    return api::WriteFrame(dir + name, f.mesh, /*overwrite=*/true);
  });
  if (!s.ok()) return Fail(s);

  // The in-memory path must give the very same stream.
  api::Result<std::vector<api::Frame>> frames = api::ReadFrames(input);
  if (!frames.ok()) return Fail(frames.status());
  api::Result<api::Encoded> mem = api::Encode(*frames);
  if (!mem.ok()) return Fail(mem.status());
  std::ifstream file(out, std::ios::binary);
  const std::vector<uint8_t> on_disk((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (mem->stream != on_disk) return std::fprintf(stderr, "the in-memory and file streams differ\n"), 6;

  api::EvalOptions first_two;  // the evaluation links and runs; its figures are tested elsewhere
  first_two.end = 2;
  api::Result<api::Evaluation> e = api::Evaluate(input, out, first_two);
  if (!e.ok()) return Fail(e.status());
  std::printf("edmc %s: %zu frames, %llu bytes, %.4f bpvf; frames 0-1: RMSE/diag %.4e\n", api::Version(), written,
              (unsigned long long)enc->bytes, enc->bpvf, e->rmse_seq_over_diag);
  return 0;
}
