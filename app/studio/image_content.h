// What each image of the views shows (no GL): the source frame, a run's decoded frame, a heatmap
// of one direction (on the decoded mesh or on the source), or A's error minus B's. The scene
// draws from this, the panels title and explain from it, so the two cannot disagree.
#pragma once

#include "app/studio/model.h"
#include "app/studio/options.h"

namespace edmc::studio {

enum class ImageKind : int {
  kNone = 0,       // an unused B slot
  kSource,         // M_t in clay
  kDecoded,        // a run's M'_t (nodes, regions)
  kErrorDecoded,   // decoded_to_source on M'_t
  kErrorSource,    // source_to_decoded on M_t
  kDiff,           // A - B on A's M'_t (decoded side) or on M_t (source side)
};

struct ImageContent {
  ImageKind kind = ImageKind::kNone;
  int side = -1;              // the run: 0 A, 1 B; -1 for the source and the A - B view
  bool diff_on_source = false;  // kDiff: on M_t (source_to_decoded of both), else on A's M'_t
  bool error() const { return kind == ImageKind::kErrorDecoded || kind == ImageKind::kErrorSource || kind == ImageKind::kDiff; }
};

// The decoded column shows A | B (comparing side by side).
bool SplitDecoded(const Model& m);
// The error column shows two images: A | B (or A | A - B), or, with one run, its two directions.
bool SplitError(const Model& m);
// The direction a single heatmap shows (kBoth while comparing: decoded_to_source).
ErrorSide SingleErrorSide(const Model& m);
ImageContent ContentOf(const Model& m, ViewId view);

}  // namespace edmc::studio
