// The public API's encoder (include/edmc/encode.h): options onto EncoderSettings as the CLI's
// flags do (one option table: api/encode_options.h), then the codec's EncodeSequence.
#include "edmc/encode.h"

#include <algorithm>
#include <charconv>
#include <functional>

#include "api/convert.h"
#include "api/encode_options.h"
#include "codec/core/parallel.h"
#include "codec/encoder.h"
#include "codec/io/sequence.h"

namespace edmc::api {
namespace {

// An option's value as the flag's text (the table parses that); nullopt = not given.
std::optional<std::string> Text(const std::optional<std::string>& v) { return v; }
std::optional<std::string> Text(bool on) { return on ? std::optional<std::string>("") : std::nullopt; }
std::optional<std::string> Text(const std::optional<int>& v) {
  return v ? std::optional<std::string>(std::to_string(*v)) : std::nullopt;
}
std::optional<std::string> Text(const std::optional<double>& v) {
  if (!v) return std::nullopt;
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, *v);  // the shortest text that reads back as *v
  return std::string(buf, r.ptr);
}

edmc::Status Apply(const char* name, const std::optional<std::string>& text, EncodeJob* job) {
  if (!text) return edmc::Status::Ok();
  const EncoderOption* row = FindEncoderOption(name);
  if (!row) return InternalError(std::string("encode option '") + name + "' has no row in the option table");
  return row->apply(*text, job);
}

edmc::Expected<EncodeJob> Job(const EncodeOptions& o) {
  EncodeJob job;
  job.settings.vertex_errors = false;  // nothing here shows per-vertex errors or keeps reconstructions
  job.settings.keep_frames = false;
#define EDMC_APPLY_OPTION(type, name) EDMC_RETURN_IF_ERROR(Apply(#name, Text(o.name), &job));
  EDMC_ENCODE_OPTIONS(EDMC_APPLY_OPTION)
#undef EDMC_APPLY_OPTION
  if (o.nodes) job.settings.max_node_share = 0.25;  // as the CLI does for an explicit --nodes
  EDMC_RETURN_IF_ERROR(ValidateSettings(job.settings));
  return job;
}

// frames [first, end) every step-th, as ListSequenceFrames picks files (before they are read, so
// a frame left out is neither cleaned nor checked there either).
edmc::Expected<std::vector<Frame>> Select(const std::vector<Frame>& frames, const FrameRange& r) {
  const int64_t end = r.end < 0 ? int64_t(frames.size()) : std::min<int64_t>(r.end, frames.size());
  std::vector<Frame> out;
  for (int64_t t = r.first; t < end; t += r.step) out.push_back(frames[size_t(t)]);
  if (out.empty()) return BadInput("--frames selects none of the " + std::to_string(frames.size()) + " frames");
  return out;
}

// --bbox-from, then the encode, on the job's threads.
edmc::Expected<EncodeResult> Run(EncodeJob& job, Progress* progress,
                                 const std::function<edmc::Expected<EncodeResult>(const EncoderSettings&)>& encode) {
  edmc::Expected<EncodeResult> r = InternalError("not run");
  RunWithThreads(job.settings.threads, [&] {
    if (!job.bbox_from.empty()) {
      edmc::Expected<Aabb> box = SequenceBoundingBox(job.bbox_from, Internal(progress));
      if (!box.ok()) return void(r = box.status().WithContext("--bbox-from"));
      job.settings.bbox = *box;
    }
    r = encode(job.settings);
  });
  return r;
}

Encoded Summary(EncodeResult&& r) {
  Encoded e;
  e.stream = std::move(r.stream);
  e.bytes = r.stream_bytes;
  e.frames = r.frames.size();
  e.source_vertices = r.source_vertices;
  e.bpvf = r.bpvf();
  e.seconds = r.seconds;
  return e;
}

}  // namespace

std::vector<EncodeOptionInfo> EncodeOptionTable() {
  static const char* const kKinds[] = {"int", "number", "text", "switch"};
  std::vector<EncodeOptionInfo> out;
  for (const EncoderOption& o : EncoderOptions())
    out.push_back({o.name, o.flag(), kKinds[int(o.kind)], o.metavar, o.fallback, o.help,
                   o.scope == EncoderOption::Scope::kInput});
  return out;
}

Result<Encoded> Encode(const std::vector<Frame>& frames, const EncodeOptions& options, Progress* progress) {
  edmc::Expected<EncodeJob> job = Job(options);
  if (!job.ok()) return ToApi(job.status());
  const bool all = job->range.first == 0 && job->range.end < 0 && job->range.step == 1;
  edmc::Expected<std::vector<Frame>> picked = all ? std::vector<Frame>{} : Select(frames, job->range);
  if (!picked.ok()) return ToApi(picked.status());
  edmc::Expected<std::vector<Mesh>> meshes = ToMeshes(all ? frames : *picked, "encode");
  if (!meshes.ok()) return ToApi(meshes.status());
  edmc::Expected<EncodeResult> r = Run(*job, progress, [&](const EncoderSettings& s) {
    return edmc::EncodeSequence(*meshes, s, Internal(progress));
  });
  if (!r.ok()) return ToApi(r.status());
  return Summary(std::move(r).value());
}

Result<Encoded> EncodeSequence(const std::string& input, const EncodeOptions& options, const std::string& output,
                               bool overwrite, Progress* progress) {
  edmc::Expected<EncodeJob> job = Job(options);
  if (!job.ok()) return ToApi(job.status());
  edmc::Expected<std::vector<std::string>> paths = ListSequenceFrames(input, job->range);
  if (!paths.ok()) return ToApi(paths.status());
  edmc::Expected<EncodeResult> r = Run(*job, progress, [&](const EncoderSettings& s) {
    FileFrames frames(*paths, size_t(s.gof_size) + 1);
    return edmc::EncodeSequence(frames, s, EncodeTarget{output, overwrite}, Internal(progress));
  });
  if (!r.ok()) return ToApi(r.status());
  return Summary(std::move(r).value());
}

}  // namespace edmc::api
