// "P-frame 4 of 10" from a worker's Progress: the stage label the UI shows beside the bar, and
// the whole job's share done, its elapsed time and an estimate of the time left.
#pragma once

#include <string>
#include <vector>

#include "app/studio/worker.h"
#include "codec/core/progress.h"

namespace edmc::studio {

std::string ProgressText(const Progress& p);
float ProgressFraction(const Progress& p);  // 0..1 within the stage

// The share of the whole job done, 0..1, by its ETA model (eta.h: every stage it will still go
// through, at learnt costs).
float JobFraction(const Worker& worker);
// "Encoding: P-frame 4 of 10", "Loading frame 3 of 10", "RD sweep: METRO, frame 2 of 10 (3 of 13)".
std::string JobStageText(const Worker& worker);
// The same and "  |  12 s, about 30 s left" (the ETA over every stage still to come).
std::string JobProgressText(const Worker& worker);
// Longest first, for the room there is: JobProgressText, then the stage and the time left, the
// time left alone, the share done.
std::vector<std::string> JobProgressTexts(const Worker& worker);
// "4.1 s", "12 s", "2 min 05 s".
std::string RoundedSeconds(double s);

}  // namespace edmc::studio
