// "P-frame 4 of 10" from a worker's Progress: the stage label the UI shows beside the bar, and
// the whole job's share done, its elapsed time and an estimate of the time left.
#pragma once

#include <string>

#include "app/studio/worker.h"
#include "codec/core/progress.h"

namespace edmc::studio {

std::string ProgressText(const Progress& p);
float ProgressFraction(const Progress& p);  // 0..1 within the stage

// The share of a whole job done, 0..1: the stages of an encode (coding the frames, entropy,
// decoding, measuring) weighted by their usual share of its time, a stream's decode and
// measurement likewise, and a sweep's points (step i of n) each as one such job.
float JobFraction(Stage stage, int done, int total, int step, int steps, bool encodes);
float JobFraction(const Worker& worker);
// Seconds left at this pace, -1 while too little is done to tell (under 3 % or half a second).
double EtaSeconds(double elapsed, float fraction);
// "P-frame 4 of 10 (point 2 of 8)  |  12 s, about 30 s left".
std::string JobProgressText(const Worker& worker);

}  // namespace edmc::studio
