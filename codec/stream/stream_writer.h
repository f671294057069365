// Writes an .edm stream while it is being encoded (docs/format.md). Chunks go to a body as the
// encoder finishes them: in memory, or in an unnamed temporary file so that an hour of capture
// never sits in RAM. Finish puts the file header, SEQH and GOFX in front (the GoF index's size
// is known only at the end: drift control and mode decisions add GoFs) and END behind, and
// writes the result in one piece (atomically, for a file). The layout is WriteStream's.
#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "codec/core/status.h"
#include "codec/stream/stream.h"

namespace edmc {

class StreamWriter {
 public:
  // `temp_file`: keep the body in a temporary file instead of memory.
  static Expected<StreamWriter> Create(bool temp_file);
  StreamWriter(StreamWriter&&) noexcept;
  StreamWriter& operator=(StreamWriter&&) noexcept;
  ~StreamWriter();

  // A TABL chunk: entropy tables for the P-frames that follow (a segment's first chunk).
  Status AddTables(const std::vector<uint8_t>& payload);
  // A NODE chunk; its bytes are charged to the next frame.
  Status AddNodeSet(const NodeSet& set);
  // IFRM or PFRM (and its residual chunk); an IFRM starts a GoF. Returns the bytes on disk of
  // this frame and of the chunks charged to it.
  Expected<uint64_t> AddFrame(const FrameChunk& frame);

  const std::vector<GofEntry>& gofs() const { return gofs_; }
  uint64_t body_bytes() const { return body_bytes_; }
  // The whole stream: header, index, body, END (what the header says is the caller's business:
  // tests write inconsistent streams on purpose).
  Expected<std::vector<uint8_t>> FinishToMemory(const SequenceHeader& header);
  // The same, written to `path` through a temporary file and a rename (never a partial file).
  // Returns the stream's size in bytes.
  Expected<uint64_t> FinishToFile(const SequenceHeader& header, const std::string& path, bool overwrite);

 private:
  StreamWriter() = default;
  Status Append(uint32_t type, const std::vector<uint8_t>& payload);
  std::vector<uint8_t> Prefix(const SequenceHeader& header) const;

  std::vector<uint8_t> memory_;             // the body, when in memory
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file_{nullptr, std::fclose};  // when in a file
  uint64_t body_bytes_ = 0;
  uint64_t pending_bytes_ = 0;  // chunks charged to the next frame
  uint32_t frames_ = 0;
  // The lowest minor version that reads what was written: 1.2 unless a 1.3 chunk (RTAN) was
  // added, so a stream that uses nothing new stays readable by older decoders, byte for byte.
  uint16_t minor_ = format::kVersionMinorBase;
  std::vector<GofEntry> gofs_;  // offsets relative to the body until Finish
};

}  // namespace edmc
