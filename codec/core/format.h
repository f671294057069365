// Every constant that reaches the .edm bitstream lives here. Never renumber; only add.
// The byte-by-byte specification is docs/format.md.
#pragma once

#include <cstdint>

namespace edmc::format {

// 8-byte signature, PNG-style: catches text-mode newline mangling and truncation at byte 0.
inline constexpr uint8_t kMagic[8] = {'E', 'D', 'M', 'C', '\r', '\n', 0x1a, '\n'};
inline constexpr uint16_t kVersionMajor = 1;  // a reader rejects any other major version
// Minors add fields and chunks; a reader decodes every older minor (tests/fixtures/streams).
// 1.1: SEQH first frame and segment length, one TABL per segment, RSDL residual chunks.
// 1.2: reconstructions that change inside a GoF: RFIN refinement, DELF deleted faces, PTCH patches.
// 1.3: RTAN tangential residuals (3-D displacements).
inline constexpr uint16_t kVersionMinor = 3;
// What a writer stamps when the stream uses nothing of a later minor (stream_writer.h).
inline constexpr uint16_t kVersionMinorBase = 2;

constexpr uint32_t FourCC(char a, char b, char c, char d) {
  return uint32_t(uint8_t(a)) | uint32_t(uint8_t(b)) << 8 | uint32_t(uint8_t(c)) << 16 |
         uint32_t(uint8_t(d)) << 24;
}
// Chunk types. Bit 5 of the first letter (lower case) marks a chunk a reader may skip when it
// does not know it; an unknown upper-case (critical) chunk makes the stream unsupported.
inline constexpr uint32_t kChunkSequenceHeader = FourCC('S', 'E', 'Q', 'H');
inline constexpr uint32_t kChunkGofIndex = FourCC('G', 'O', 'F', 'X');
inline constexpr uint32_t kChunkEntropyTables = FourCC('T', 'A', 'B', 'L');
inline constexpr uint32_t kChunkNodeSet = FourCC('N', 'O', 'D', 'E');
inline constexpr uint32_t kChunkIFrame = FourCC('I', 'F', 'R', 'M');
inline constexpr uint32_t kChunkPFrame = FourCC('P', 'F', 'R', 'M');
inline constexpr uint32_t kChunkResidual = FourCC('R', 'S', 'D', 'L');  // 1.1: after its PFRM
inline constexpr uint32_t kChunkTangential = FourCC('R', 'T', 'A', 'N');  // 1.3: after its RSDL
// 1.2, after a PFRM (and its RSDL), in this order: the edits of that P-frame's reconstruction.
inline constexpr uint32_t kChunkRefinement = FourCC('R', 'F', 'I', 'N');
inline constexpr uint32_t kChunkDeletedFaces = FourCC('D', 'E', 'L', 'F');
inline constexpr uint32_t kChunkPatch = FourCC('P', 'T', 'C', 'H');
inline constexpr uint32_t kChunkEnd = FourCC('E', 'N', 'D', ' ');

inline bool IsOptionalChunk(uint32_t type) { return (type & 0x20) != 0; }

enum class FrameType : uint8_t { kIntra = 0, kPredicted = 1 };

// How a node set was chosen (NODE chunk, 1.1). kCarried: taken over from the previous GoF.
enum class NodeLayout : uint8_t { kUniform = 0, kSimplify = 1, kAdmm = 2, kCarried = 3, kUnknown = 255 };
// The CLI's --node-layout words ("uniform", "simplify", "admm"), "carried", or "-" (1.0 streams).
inline const char* NodeLayoutName(NodeLayout l) {
  switch (l) {
    case NodeLayout::kUniform: return "uniform";
    case NodeLayout::kSimplify: return "simplify";
    case NodeLayout::kAdmm: return "admm";
    case NodeLayout::kCarried: return "carried";
    case NodeLayout::kUnknown: break;
  }
  return "-";
}

// How P-frame rotations and translations are entropy coded (sequence header field).
enum class RtCoding : uint8_t {
  kHuffmanFloat = 0,      // paper mode: float32, two static Huffman codes over the sequence
  kQuantizedAdaptive = 1, // quantised, temporally predicted, adaptive range coder (method.md 7)
};

// Limits a reader enforces before allocating (a stream beyond them is rejected as corrupt).
inline constexpr uint32_t kMaxFrames = 1u << 20;
inline constexpr uint32_t kMaxVerticesPerFrame = 1u << 26;
inline constexpr uint32_t kMaxNodes = 1u << 16;
inline constexpr uint32_t kMaxNodeSets = kMaxFrames;  // at most one per GoF
inline constexpr uint32_t kMaxChunkBytes = 1u << 30;
// The largest .edm file a reader maps (64 GiB; a 20k-vertex capture takes ~1 MB a second).
inline constexpr uint64_t kMaxStreamFileBytes = 1ull << 36;
// The coordinate range of the codec (docs/hardening.md): source frames and the header's
// bounding box lie within +-kMaxAbsCoordinate scene units. float32 still resolves 0.06 units at
// 1e6, so this covers metres, millimetres and odd capture units; a 1e30 is a broken exporter.
inline constexpr float kMaxAbsCoordinate = 1e6f;
// A decoded vertex farther than this many bbox diagonals from the bbox centre is implausible:
// every vertex the encoder sends lies within the bbox plus its drift bound (1% by default).
inline constexpr float kMaxDecodedReach = 10;

}  // namespace edmc::format
