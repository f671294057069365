#include "codec/stream/concat.h"

#include <cstring>
#include <string>

namespace edmc {

namespace {

bool SameFloat(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool SameBox(const Aabb& a, const Aabb& b) {
  for (int i = 0; i < 3; ++i)
    if (!SameFloat(a.min[i], b.min[i]) || !SameFloat(a.max[i], b.max[i])) return false;
  return true;
}

// Everything but the frame range must be the same in every shard.
Status CheckSettings(const SequenceHeader& a, const SequenceHeader& b, const std::string& name) {
  auto differs = [&](const char* what) { return UsageError(name + ": its " + std::string(what) + " differs from shard 1's"); };
  if (a.gof_size != b.gof_size) return differs("GoF size");
  if (a.qp != b.qp || a.level != b.level) return differs("I-frame settings (qp, level)");
  if (a.binding_q != b.binding_q || a.rt_coding != b.rt_coding) return differs("P-frame settings (binding q, R/T coding)");
  if (!SameFloat(a.rotation_step, b.rotation_step) || !SameFloat(a.translation_step, b.translation_step))
    return differs("quantisation steps");
  if (!SameBox(a.bbox, b.bbox)) return differs("bounding box (encode every shard with the same --bbox-from)");
  if (a.segment_frames != b.segment_frames) return differs("segment length");
  return Status::Ok();
}

}  // namespace

Expected<StreamContent> ConcatStreams(std::vector<StreamContent> shards) {
  if (shards.empty()) return UsageError("concat: no shards");
  StreamContent out;
  out.header = shards[0].header;
  out.header.frame_count = 0;
  out.header.source_vertices = 0;
  const uint32_t segment = out.header.segment_frames;
  for (size_t k = 0; k < shards.size(); ++k) {
    StreamContent& s = shards[k];
    const std::string name = "shard " + std::to_string(k + 1);
    EDMC_RETURN_IF_ERROR(CheckSettings(out.header, s.header, name));
    if (segment == 0) return UsageError(name + ": encoded without segments (--segment 0); shards must be cut at segments");
    const uint32_t expected_first = out.header.first_frame + out.header.frame_count;
    if (s.header.first_frame != expected_first)
      return UsageError(name + ": starts at source frame " + std::to_string(s.header.first_frame) + ", expected " +
                        std::to_string(expected_first) + " (shards must be consecutive and in order)");
    if (k + 1 < shards.size() && s.header.frame_count % segment != 0)
      return UsageError(name + ": " + std::to_string(s.header.frame_count) + " frames is not a multiple of the segment (" +
                        std::to_string(segment) + "): only the last shard may end inside a segment");
    const uint32_t frame_base = out.header.frame_count, set_base = uint32_t(out.node_sets.size()),
                   table_base = uint32_t(out.tables.size());
    if (uint64_t(frame_base) + s.header.frame_count > format::kMaxFrames) return UsageError(name + ": too many frames in all");
    // Node-set ids are renumbered in order of appearance, as one encode numbers them.
    std::vector<std::pair<uint32_t, uint32_t>> ids;  // (old, new)
    for (NodeSet& n : s.node_sets) {
      ids.emplace_back(n.id, set_base + uint32_t(ids.size()) + 1);
      n.id = ids.back().second;
    }
    for (NodeSet& n : s.node_sets) {
      if (n.carried_from) {  // reuse stays inside a segment, so inside the shard
        bool found = false;
        for (const auto& [old_id, new_id] : ids)
          if (n.carried_from == old_id) n.carried_from = new_id, found = true;
        if (!found) return UsageError(name + ": node set " + std::to_string(n.id) + " is carried from outside the shard");
      }
      out.node_sets.push_back(std::move(n));
    }
    for (FrameChunk& f : s.frames) {
      f.index += frame_base;
      for (const auto& [old_id, new_id] : ids)
        if (f.node_set == old_id && f.type == format::FrameType::kPredicted) {
          f.node_set = new_id;
          break;
        }
      if (f.tables) f.tables += table_base;
      out.frames.push_back(std::move(f));
    }
    for (std::vector<uint8_t>& t : s.tables) out.tables.push_back(std::move(t));
    out.header.frame_count += s.header.frame_count;
    out.header.source_vertices += s.header.source_vertices;
  }
  return out;
}

}  // namespace edmc
