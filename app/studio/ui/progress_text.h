// "P-frame 4 of 10" from a worker's Progress: the stage label the UI shows beside the bar.
#pragma once

#include <string>

#include "codec/core/progress.h"

namespace edmc::studio {

std::string ProgressText(const Progress& p);
float ProgressFraction(const Progress& p);  // 0..1 within the stage

}  // namespace edmc::studio
