// The stream fuzzer's mutator (tests/fuzz/stream_reseal.h) and its seeds: resealing a valid
// stream changes nothing, and a stream whose payload byte was flipped, once resealed, passes
// every container check, so the fuzzer's mutations reach the payload decoders.
#include <gtest/gtest.h>

#include <filesystem>

#include "codec/core/file_util.h"
#include "codec/decoder.h"
#include "codec/stream/container.h"
#include "tests/fuzz/stream_reseal.h"

namespace edmc {
namespace {

std::vector<std::vector<uint8_t>> StreamSeeds() {
  std::vector<std::vector<uint8_t>> seeds;
  for (const auto& e : std::filesystem::directory_iterator(std::string(EDMC_FUZZ_CORPUS_DIR) + "/stream"))
    seeds.push_back(*ReadFileBytes(e.path().string()));
  return seeds;
}

TEST(FuzzReseal, SeedsDecodeAndResealToThemselves) {
  const auto seeds = StreamSeeds();
  ASSERT_GE(seeds.size(), 5u);
  for (const std::vector<uint8_t>& s : seeds) {
    EXPECT_TRUE(DecodeSequence(s).ok());
    EXPECT_EQ(fuzz::Reseal(s.data(), s.size()), s);
  }
}

TEST(FuzzReseal, MutatedPayloadsPassTheContainerChecks) {
  size_t reached = 0, total = 0;
  for (const std::vector<uint8_t>& seed : StreamSeeds()) {
    for (size_t at = kFileHeaderBytes; at < seed.size(); at += 7) {
      std::vector<uint8_t> bad = seed;
      bad[at] ^= 0x5a;
      const std::vector<uint8_t> sealed = fuzz::Reseal(bad.data(), bad.size());
      ++total;
      const Expected<StreamContent> s = ReadStream(sealed);
      // What may still fail is a chunk's meaning, never its framing (ParseContainer's messages).
      if (!s.ok()) {
        for (const char* framing : {"checksum mismatch", "no END chunk", "trailing bytes after END", "bytes, ", "bad magic"})
          EXPECT_EQ(s.status().message().find(framing), std::string::npos) << s.status().message();
      }
      reached += s.ok();
    }
  }
  EXPECT_GT(reached, total / 2) << "most flipped bytes should reach the payload decoders";
}

// Inputs the fuzzers found (tests/fuzz/regressions/<target>): each is refused as corrupt.
TEST(FuzzReseal, FuzzFindingsAreCorruptStreams) {
  size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(EDMC_FUZZ_CORPUS_DIR) + "/../regressions/stream")) {
    const std::vector<uint8_t> bytes = *ReadFileBytes(e.path().string());
    const Expected<DecodeResult> d = DecodeSequence(bytes);
    EXPECT_EQ(d.status().code(), ErrorCode::kCorruptStream) << e.path() << ": " << d.status().message();
    ++n;
  }
  EXPECT_GE(n, 1u);
}

}  // namespace
}  // namespace edmc
