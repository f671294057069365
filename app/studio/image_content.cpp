#include "app/studio/image_content.h"

namespace edmc::studio {

bool SplitDecoded(const Model& m) { return m.comparing() && !m.compare.flip; }

bool SplitError(const Model& m) {
  if (m.comparing()) return !m.compare.flip;
  return m.result && m.view.error_side == ErrorSide::kBoth;
}

ErrorSide SingleErrorSide(const Model& m) {
  return m.view.error_side == ErrorSide::kSource ? ErrorSide::kSource : ErrorSide::kDecoded;
}

namespace {

ImageKind ErrorKind(ErrorSide s) { return s == ErrorSide::kSource ? ImageKind::kErrorSource : ImageKind::kErrorDecoded; }

// The run a full-size (flipped) comparison shows.
int ShownSide(const Model& m) { return m.comparing() && m.compare.flip && m.compare.show_b ? 1 : 0; }

ImageContent Diff(const Model& m) { return {ImageKind::kDiff, -1, SingleErrorSide(m) == ErrorSide::kSource}; }

}  // namespace

ImageContent ContentOf(const Model& m, ViewId view) {
  // A - B takes B's heatmap beside A's; flipped, each run shows its own.
  const bool diff = m.comparing() && m.view.ab_diff && !m.compare.flip;
  switch (view) {
    case ViewId::kSource: return {ImageKind::kSource, -1};
    case ViewId::kDecoded: return {ImageKind::kDecoded, ShownSide(m)};
    case ViewId::kDecodedB: return SplitDecoded(m) ? ImageContent{ImageKind::kDecoded, 1} : ImageContent{};
    case ViewId::kError:
      if (!m.comparing() && SplitError(m)) return {ImageKind::kErrorSource, 0};  // missing surface first
      return {ErrorKind(SingleErrorSide(m)), ShownSide(m)};
    case ViewId::kErrorB:
      if (!SplitError(m)) return {};
      if (!m.comparing()) return {ImageKind::kErrorDecoded, 0};
      return diff ? Diff(m) : ImageContent{ErrorKind(SingleErrorSide(m)), 1};
  }
  return {};
}

}  // namespace edmc::studio
