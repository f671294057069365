// Starts the studio's jobs (jobs.h) on the worker and applies what they produce to the Model.
// The posted closures run on the UI thread (RunQueue), so the Model is only ever touched there.
// The Model must outlive the Worker (declare it first), which joins its thread on destruction.
#pragma once

#include <string>

#include "app/studio/model.h"
#include "app/studio/worker.h"
#include "codec/io/sequence.h"

namespace edmc::studio {

// Opens a sequence (folder, pattern, mesh file) or a .edm stream. For a stream, `source` names
// its source sequence (for the heatmap); without one, the sequence already open is used when it
// matches the stream's frame count and bounding box. Returns false if a job is running.
bool StartOpen(Model& model, Worker& worker, const std::string& path, const FrameRange& range,
               const std::string& source = "");
// Encodes the open sequence with model.settings (false if busy or nothing is open).
bool StartEncode(Model& model, Worker& worker);
// Sweeps key-node counts and the Draco all-intra baseline in the background (false if busy);
// every point becomes a run.
bool StartRdSweep(Model& model, Worker& worker);
// Opens two streams of one sequence as an A/B pair (compare on). `source` names their source
// sequence; empty: the open sequence when it matches, else the streams alone.
bool StartCompare(Model& model, Worker& worker, const std::string& a, const std::string& b,
                  const std::string& source = "", const FrameRange& source_range = {});
// Encodes Draco all-intra at `qp` (default: run A's; the reference of the caption's bpvf
// ratio), as a run that is listed but not shown; false if busy, nothing is open, or such a run
// exists already.
bool StartDracoReference(Model& model, Worker& worker, int qp = -1);
// The equal-rate demo (the same bits, two codecs): encodes Draco all-intra at the qp whose rate
// is nearest run A's (a few rate-only encodes, NextRateProbe), then compares A with it on one
// camera and one locked scale. False if busy, nothing is open, or A is itself all-intra.
bool StartEqualRateDraco(Model& model, Worker& worker);
// The Draco demo by `match`: equal quality (the default; the qp whose sequence RMSE is nearest
// A's, found by a few measured encodes, NextQualityProbe) or equal rate (StartEqualRateDraco).
// The pairing is kept in model.draco_pair for the captions. Equal quality also needs A measured.
bool StartDracoPair(Model& model, Worker& worker, DracoMatch match);
// Encodes A's and B's settings again with fixed GoFs (WithFixedGofs) and compares the two new
// runs: for runs whose I/P decisions cut their GoFs differently. False if busy or no pair.
bool StartFixedRerun(Model& model, Worker& worker);
// The listed Draco run at `qp` (-1 if none).
int DracoRunAt(const Model& model, int qp);

// The metric settings every studio job uses (the same METRO sampling as `edmc eval`).
MetricOptions StudioMetricOptions();

}  // namespace edmc::studio
