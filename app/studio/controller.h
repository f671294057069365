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
// Sweeps key-node counts and the all-intra baseline in the background (false if busy).
bool StartRdSweep(Model& model, Worker& worker);

// The metric settings every studio job uses (the same METRO sampling as `edmc eval`).
MetricOptions StudioMetricOptions();

}  // namespace edmc::studio
