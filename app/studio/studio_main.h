// edmc-studio's main(): options, the platform (a window, or headless when asked or when there is
// no display), and the frame loop with its startup actions (--screenshot, --record, --quit-after).
#pragma once

#include "app/studio/options.h"
#include "app/studio/platform/platform.h"
#include "app/studio/studio_app.h"

namespace edmc::studio {

// Runs frames until the window closes, Quit, or the startup actions are done. Returns the exit
// code (app/common/exit_codes.h): headless runs fail with the first job's error.
int RunStudio(StudioApp& app, Platform& platform, const StudioOptions& options, bool headless);

int StudioMain(int argc, char** argv);

}  // namespace edmc::studio
