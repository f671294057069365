#include "app/studio/recent.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace edmc::studio {

namespace fs = std::filesystem;

std::string RecentConfigDir() {
  if (const char* d = std::getenv("EDMC_STUDIO_CONFIG"); d && *d) return d;
  if (const char* x = std::getenv("XDG_CONFIG_HOME"); x && *x) return (fs::path(x) / "edmc-studio").string();
  if (const char* h = std::getenv("HOME"); h && *h) return (fs::path(h) / ".config" / "edmc-studio").string();
  return "";
}

std::vector<std::string> LoadRecent(const std::string& dir) {
  std::vector<std::string> out;
  if (dir.empty()) return out;
  std::ifstream in(fs::path(dir) / "recent.txt");
  for (std::string line; std::getline(in, line) && out.size() < kMaxRecent;)
    if (!line.empty()) out.push_back(line);
  return out;
}

bool SaveRecent(const std::string& dir, const std::vector<std::string>& paths) {
  if (dir.empty()) return false;
  std::error_code ec;
  fs::create_directories(dir, ec);
  std::ofstream out(fs::path(dir) / "recent.txt", std::ios::trunc);
  for (const std::string& p : paths) out << p << "\n";
  return bool(out);
}

void NoteRecent(std::vector<std::string>& recent, const std::string& path) {
  std::error_code ec;
  const fs::path abs = fs::absolute(path, ec);
  const std::string p = ec ? path : abs.lexically_normal().string();
  std::erase(recent, p);
  recent.insert(recent.begin(), p);
  if (recent.size() > kMaxRecent) recent.resize(kMaxRecent);
}

}  // namespace edmc::studio
