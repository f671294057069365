// libFuzzer: the .edm reader and decoder (scripts/fuzz.sh). The custom mutator reseals each
// mutation (stream_reseal.h) so that most inputs pass the container's checks and reach the
// payload decoders; one in 16 is left as mutated, for the container's own checks.
#include <cstring>

#include "codec/decoder.h"
#include "tests/fuzz/stream_reseal.h"

extern "C" size_t LLVMFuzzerMutate(uint8_t* data, size_t size, size_t max_size);

extern "C" size_t LLVMFuzzerCustomMutator(uint8_t* data, size_t size, size_t max_size, unsigned int seed) {
  size = LLVMFuzzerMutate(data, size, max_size);
  if (seed % 16 == 0) return size;
  const std::vector<uint8_t> sealed = edmc::fuzz::Reseal(data, size);
  if (sealed.size() > max_size) return size;
  std::memcpy(data, sealed.data(), sealed.size());
  return sealed.size();
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace edmc;
  Expected<ParsedStream> s = ParseStream(data, size);
  if (!s.ok()) return 0;
  // Keep one run short: a valid header may declare a million frames of a million vertices.
  if (s->content.frames.size() > 64 || s->content.header.source_vertices > 200000) return 0;
  (void)DecodeFrames(*s, 0, s->content.frames.size(), [](ReconstructedFrame&&) { return Status::Ok(); });
  return 0;
}
