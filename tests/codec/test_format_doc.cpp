// docs/format.md against the writer: every size the document states (file header, chunk
// framing, SEQH in both versions, GoF index entries, version numbers) is read out of the
// Markdown and compared with the bytes the codec writes, so the two cannot drift apart again
// (issue 11, case 11: the document once said 58 bytes where the stream said 52).
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "codec/core/format.h"
#include "codec/stream/chunks.h"
#include "codec/stream/container.h"
#include "codec/stream/stream.h"

namespace edmc {
namespace {

std::string FormatDoc() {
  std::ifstream in(std::string(EDMC_ASSETS_DIR) + "/../docs/format.md");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The text of the section that starts with `heading` up to the next heading.
std::string Section(const std::string& doc, const std::string& heading) {
  const size_t at = doc.find(heading);
  if (at == std::string::npos) return "";
  const size_t end = doc.find("\n#", at + heading.size());
  return doc.substr(at, end == std::string::npos ? std::string::npos : end - at);
}

// Sums the numeric "size" column of the first table in `section` (column `column`, 0-based);
// rows whose text contains `skip` (if not empty) are left out. Non-numeric sizes (L) count 0.
size_t SumSizes(const std::string& section, int column, const std::string& skip = "") {
  size_t sum = 0;
  std::istringstream lines(section);
  std::string line;
  bool in_table = false;
  while (std::getline(lines, line)) {
    if (line.rfind("|", 0) != 0) {
      if (in_table) break;
      continue;
    }
    in_table = true;
    if (!skip.empty() && line.find(skip) != std::string::npos) continue;
    std::vector<std::string> cells;
    std::stringstream row(line.substr(1));
    for (std::string cell; std::getline(row, cell, '|');) cells.push_back(cell);
    if (int(cells.size()) <= column) continue;
    const std::string cell = cells[size_t(column)];
    if (cell.find_first_not_of(" 0123456789") == std::string::npos && cell.find_first_of("0123456789") != std::string::npos)
      sum += std::stoul(cell);
  }
  return sum;
}

size_t Captured(const std::string& text, const std::string& pattern, int group = 1) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex(pattern))) return 0;
  return std::stoul(m[group].str());
}

TEST(FormatDoc, FileHeaderAndChunkFramingMatchTheWriter) {
  const std::string doc = FormatDoc();
  ASSERT_FALSE(doc.empty()) << "docs/format.md not found";
  const std::string header = Section(doc, "## File header");
  EXPECT_EQ(Captured(header, R"(## File header \((\d+) bytes\))"), FileHeaderBytes().size());
  EXPECT_EQ(SumSizes(header, 1), FileHeaderBytes().size());
  EXPECT_EQ(Captured(header, R"(\| version minor \| (\d+))"), format::kVersionMinor);
  EXPECT_EQ(Captured(header, R"(\| version major \| (\d+))"), format::kVersionMajor);
  // The chunk table: type, length, payload L, CRC.
  const std::vector<uint8_t> payload(5, 0x42);
  EXPECT_EQ(SumSizes(Section(doc, "## Chunks"), 0), ChunkBytes(format::kChunkEnd, payload).size() - payload.size());
  EXPECT_EQ(Captured(doc, R"(payload length L \(at most 2\^(\d+)\))"), 30u);
  EXPECT_EQ(format::kMaxChunkBytes, 1u << 30);
}

TEST(FormatDoc, SequenceHeaderSizesMatchTheWriter) {
  const std::string seqh = Section(FormatDoc(), "### `SEQH`");
  const size_t v11 = Captured(seqh, R"(\((\d+) bytes; (\d+) in version 1\.0\))", 1);
  const size_t v10 = Captured(seqh, R"(\((\d+) bytes; (\d+) in version 1\.0\))", 2);
  EXPECT_EQ(v11, chunks::EncodeHeader(SequenceHeader{}).size());
  EXPECT_EQ(v10, chunks::kHeaderBytesV10);
  EXPECT_EQ(SumSizes(seqh, 0), v11) << "the field table does not add up to the stated size";
  EXPECT_EQ(SumSizes(seqh, 0, "1.1)"), v10) << "the 1.0 fields do not add up to the 1.0 size";
}

TEST(FormatDoc, AWrittenStreamHasTheDocumentedLayout) {
  StreamContent s;
  s.header.frame_count = 1;
  s.header.gof_size = 1;
  s.header.qp = 11;
  s.header.source_vertices = 3;
  s.header.bbox.min = Vec3(0, 0, 0);
  s.header.bbox.max = Vec3(1, 1, 1);
  FrameChunk f;
  f.source_vertices = 3;
  f.payload = {1, 2, 3};  // WriteStream lays chunks out; it does not decode Draco
  s.frames.push_back(f);
  const std::vector<uint8_t> bytes = WriteStream(s);
  const std::string doc = FormatDoc();
  const size_t seqh_size = Captured(Section(doc, "### `SEQH`"), R"(\((\d+) bytes;)");
  Expected<std::vector<ChunkView>> chunks = ParseContainer(bytes.data(), bytes.size());
  ASSERT_TRUE(chunks.ok()) << chunks.status().message();
  ASSERT_GE(chunks->size(), 2u);
  EXPECT_EQ((*chunks)[0].offset, Captured(doc, R"(## File header \((\d+) bytes\))"));
  EXPECT_EQ((*chunks)[0].size, seqh_size) << "the SEQH length field";
  const size_t entry = Captured(Section(doc, "### `GOFX`"), R"(entries of (\d+) bytes)");
  EXPECT_EQ((*chunks)[1].size, 4 + entry * 1) << "GOFX: u32 count and one entry";
  EXPECT_EQ(entry, chunks::kGofEntryBytes);
}

}  // namespace
}  // namespace edmc
