// Recently opened sequences and streams, remembered across sessions in a small text file (one
// path a line, newest first) in $EDMC_STUDIO_CONFIG, else $XDG_CONFIG_HOME/edmc-studio, else
// ~/.config/edmc-studio. Only the window studio reads and writes it: headless runs (tests,
// pictures) neither depend on nor change what a user opened.
#pragma once

#include <string>
#include <vector>

namespace edmc::studio {

inline constexpr size_t kMaxRecent = 10;

// The folder, "" when no home is known.
std::string RecentConfigDir();
// Reads dir/recent.txt; missing or unreadable gives an empty list.
std::vector<std::string> LoadRecent(const std::string& dir);
// Writes dir/recent.txt (creating dir); false when it cannot.
bool SaveRecent(const std::string& dir, const std::vector<std::string>& paths);
// `path` to the front, once, at most kMaxRecent kept.
void NoteRecent(std::vector<std::string>& recent, const std::string& path);

}  // namespace edmc::studio
