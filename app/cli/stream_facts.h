// What `edmc info` reports of a stream, gathered once from its chunks (no mesh decoded) and then
// printed as the console table or written as JSON (info --json).
#pragma once

#include <string>
#include <vector>

#include "app/common/bits_split.h"
#include "codec/decoder.h"
#include "codec/frame_edits.h"

namespace edmc::cli {

struct GofRow {
  GofEntry entry;
  const NodeSet* nodes = nullptr;  // its P-frames' node set (null: an I-frame alone)
  size_t node_count = 0;
  std::string key;                 // the key frame, "-" or "from set N" for a carried set
};

struct FrameRow {
  FrameInfo info;
  BitsSplit split;
  EditCounts edits;
};

struct StreamFacts {
  const StreamContent* content = nullptr;
  uint64_t bytes = 0;
  size_t table_bytes = 0;
  std::vector<GofRow> gofs;
  std::vector<FrameRow> frames;
  BitsSplit p_frames;  // summed over P-frames
  uint64_t p_frame_vertices = 0;
};

// kCorruptStream naming the frame whose edit chunks cannot be read.
Expected<StreamFacts> GatherFacts(const StreamContent& s, uint64_t bytes);

std::string InfoTable(const StreamFacts& f);
std::string InfoJson(const StreamFacts& f);

}  // namespace edmc::cli
