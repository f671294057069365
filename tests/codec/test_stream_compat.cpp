// Old streams keep decoding (the stream is versioned: a new chunk or field never breaks decoding
// of streams written before it). Each fixture in tests/fixtures/streams was written by an
// earlier version; the CRC of what it decodes to was computed by that version's decoder.
#include <gtest/gtest.h>

#include <cctype>
#include <string>

#include "codec/core/crc32.h"
#include "codec/core/file_util.h"
#include "codec/decoder.h"
#include "codec/stream/stream.h"

namespace edmc {
namespace {

std::string Fixture(const std::string& name) { return std::string(EDMC_FIXTURES_DIR) + "/streams/" + name; }

uint32_t DecodedCrc(const DecodeResult& d) {
  uint32_t crc = 0;
  for (const ReconstructedFrame& f : d.frames) {
    crc = Crc32(f.mesh.positions.data(), f.mesh.positions.size() * sizeof(Vec3), crc);
    crc = Crc32(f.mesh.faces.data(), f.mesh.faces.size() * sizeof(Face), crc);
  }
  return crc;
}

struct Case {
  const char* file;
  uint16_t minor;
  size_t frames;
  uint32_t crc;
};

class OldStream : public ::testing::TestWithParam<Case> {};

TEST_P(OldStream, DecodesToWhatItsVersionDecoded) {
  const Case& c = GetParam();
  Expected<std::vector<uint8_t>> bytes = ReadFileBytes(Fixture(c.file));
  ASSERT_TRUE(bytes.ok()) << bytes.status().message();
  Expected<StreamContent> content = ReadStream(*bytes);
  ASSERT_TRUE(content.ok()) << content.status().message();
  EXPECT_EQ(content->version_minor, c.minor);
  EXPECT_EQ(content->header.first_frame, 0u);  // fields a 1.0 stream does not have read as 0
  Expected<DecodeResult> decoded = DecodeSequence(*bytes);
  ASSERT_TRUE(decoded.ok()) << decoded.status().message();
  ASSERT_EQ(decoded->frames.size(), c.frames);
  EXPECT_EQ(DecodedCrc(*decoded), c.crc);
}

INSTANTIATE_TEST_SUITE_P(Fixtures, OldStream,
                         ::testing::Values(Case{"v1.0_cesiumman_huffman.edm", 0, 7, 0x0e1dbcefu},
                                           Case{"v1.0_cesiumman_adaptive.edm", 0, 7, 0xc2a85240u},
                                           Case{"v1.0_cesiumman_drift.edm", 0, 12, 0x40c6d415u},
                                           Case{"v1.1_cesiumman_residual.edm", 1, 8, 0xd0843a27u},
                                           Case{"v1.1_cesiumman_segments_reuse.edm", 1, 12, 0x2fa96fc0u},
                                           Case{"v1.1_cesiumman_huffman_residual.edm", 1, 6, 0xe4f92e53u},
                                           Case{"v1.2_cesiumman_edits.edm", 2, 6, 0x13474000u},
                                           Case{"v1.3_cesiumman_tangential.edm", 3, 6, 0x3c0c0f0bu}),
                         [](const auto& info) {
                           std::string name = info.param.file;
                           for (char& c : name)
                             if (!isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

}  // namespace
}  // namespace edmc
