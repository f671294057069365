// Between the public API's plain types (include/edmc/) and the codec's: the only place that knows
// both, so a change inside the codec stops here.
#pragma once

#include <string>
#include <vector>

#include "codec/core/progress.h"
#include "codec/core/status.h"
#include "codec/geometry/mesh.h"
#include "codec/stream/frame_info.h"
#include "edmc/frame.h"
#include "edmc/status.h"

namespace edmc::api {

// A nested class reaches Progress's private impl_: callers of the API get no accessor to it.
struct Progress::Impl {
  edmc::Progress progress;
  static edmc::Progress* Of(Progress* p) { return p ? &p->impl_->progress : nullptr; }
};

inline edmc::Progress* Internal(Progress* p) { return Progress::Impl::Of(p); }

Status ToApi(const edmc::Status& s);
template <typename T>
Result<T> ToApi(const edmc::Expected<T>& e) {
  if (!e.ok()) return ToApi(e.status());
  return *e;
}

// A caller's frame as the codec reads a file: shape checked, then validated and cleaned
// (degenerate and duplicate faces, unused vertices), coordinates within the codec's range.
// clean = false: shape and indices checked only (a frame to write as it is). `name` prefixes
// errors ("frame 3").
edmc::Expected<Mesh> ToMesh(const Frame& frame, const std::string& name, bool clean = true);
edmc::Expected<std::vector<Mesh>> ToMeshes(const std::vector<Frame>& frames, const char* what);
Frame ToFrame(const Mesh& mesh);
FrameFacts ToFacts(const FrameInfo& info);

}  // namespace edmc::api
