// The public API's decoder (include/edmc/decode.h) over the codec's ParseStream / DecodeGof.
#include "edmc/decode.h"

#include "api/convert.h"
#include "codec/core/file_util.h"
#include "codec/core/format.h"
#include "codec/decoder.h"
#include "codec/geometry/topology.h"

namespace edmc::api {

struct Decoder::Impl {
  ParsedStream stream;
  StreamInfo info;
};

namespace {

StreamInfo Describe(const ParsedStream& s, uint64_t bytes) {
  const SequenceHeader& h = s.content.header;
  StreamInfo i;
  i.bytes = bytes;
  i.frames = uint32_t(s.content.frames.size());
  i.gofs = uint32_t(s.content.gofs.size());
  i.gof_size = h.gof_size;
  i.qp = h.qp;
  i.level = h.level;
  i.rt_coding = h.rt_coding == format::RtCoding::kHuffmanFloat ? "huffman" : "adaptive";
  i.source_vertices = h.source_vertices;
  i.bpvf = h.source_vertices ? 8.0 * double(bytes) / double(h.source_vertices) : 0;
  for (int a = 0; a < 3; ++a) {
    i.bbox_min[size_t(a)] = h.bbox.min[a];
    i.bbox_max[size_t(a)] = h.bbox.max[a];
  }
  i.first_frame = h.first_frame;
  i.segment_frames = h.segment_frames;
  i.version_minor = s.content.version_minor;
  for (const FrameInfo& f : DescribeFrames(s.content)) i.frame_facts.push_back(ToFacts(f));
  return i;
}

// What `edmc decode` writes: the reconstruction without its ghosts (vertices in no face, kept
// inside the codec so that indices and bindings keep their meaning, method.md 7).
DecodedFrame ToDecoded(ReconstructedFrame&& f) { return {ToFrame(WithoutUnreferencedVertices(f.mesh)), ToFacts(f.info)}; }

}  // namespace

Decoder::Decoder(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Decoder::Decoder(Decoder&&) noexcept = default;
Decoder& Decoder::operator=(Decoder&&) noexcept = default;
Decoder::~Decoder() = default;

Result<Decoder> Decoder::Open(std::vector<uint8_t> bytes) {
  edmc::Expected<ParsedStream> s = ParseStream(bytes.data(), bytes.size());
  if (!s.ok()) return ToApi(s.status());
  auto impl = std::make_unique<Impl>();
  impl->info = Describe(*s, bytes.size());
  impl->stream = std::move(s).value();
  return Decoder(std::move(impl));
}

Result<Decoder> Decoder::OpenFile(const std::string& path) {
  edmc::Expected<MappedFile> bytes = MappedFile::Open(path, format::kMaxStreamFileBytes);
  if (!bytes.ok()) return ToApi(bytes.status());
  edmc::Expected<ParsedStream> s = ParseStream(bytes->data(), bytes->size());
  if (!s.ok()) return ToApi(s.status().WithContext(path));
  auto impl = std::make_unique<Impl>();
  impl->info = Describe(*s, bytes->size());
  impl->stream = std::move(s).value();
  return Decoder(std::move(impl));
}

const StreamInfo& Decoder::info() const { return impl_->info; }
size_t Decoder::frame_count() const { return impl_->stream.content.frames.size(); }
size_t Decoder::gof_count() const { return impl_->stream.content.gofs.size(); }

Result<std::vector<DecodedFrame>> Decoder::DecodeGof(size_t g, Progress* progress) const {
  if (g >= gof_count()) return Status(ErrorCode::kUsage, "GoF " + std::to_string(g) + " is past the stream's " +
                                                             std::to_string(gof_count()));
  if (IsCancelled(Internal(progress))) return Status(ErrorCode::kCancelled, "cancelled");
  Report(Internal(progress), Stage::kDecoding, int(impl_->stream.content.gofs[g].first_frame), int(frame_count()));
  edmc::Expected<std::vector<ReconstructedFrame>> frames = edmc::DecodeGof(impl_->stream, g);
  if (!frames.ok()) return ToApi(frames.status());
  std::vector<DecodedFrame> out;
  for (ReconstructedFrame& f : *frames) out.push_back(ToDecoded(std::move(f)));
  return out;
}

Status Decoder::DecodeAll(const std::function<Status(DecodedFrame&&)>& sink, Progress* progress) const {
  Status from_sink;
  edmc::Status s = DecodeFrames(impl_->stream, 0, frame_count(), [&](ReconstructedFrame&& f) -> edmc::Status {
    from_sink = sink(ToDecoded(std::move(f)));
    return from_sink.ok() ? edmc::Status::Ok() : edmc::Status(edmc::ErrorCode::kInternal, "stopped by the sink");
  }, Internal(progress));
  if (!from_sink.ok()) return from_sink;
  return ToApi(s);
}

Result<StreamInfo> Info(const std::string& path) {
  Result<Decoder> d = Decoder::OpenFile(path);
  if (!d.ok()) return d.status();
  return d->info();
}

}  // namespace edmc::api
