// A file and folder browser drawn with ImGui (Debian's ImGui has no file dialog): folders to walk,
// .obj / .ply / .edm files to open, "Open this folder" for a sequence folder, and a path field.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <system_error>

#include "app/studio/ui/format.h"
#include "app/studio/ui/panels.h"
#include "app/studio/ui/theme.h"
#include "codec/io/sequence.h"

namespace edmc::studio {

namespace fs = std::filesystem;

namespace {

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
  return s;
}

bool IsMesh(const std::string& ext) { return ext == ".obj" || ext == ".ply"; }

// Lists folders and openable files, folders first, each group in natural order.
void Refresh(BrowserState& b) {
  b.entries.clear();
  b.mesh_files = 0;
  b.error.clear();
  b.listed_dir = b.dir;
  std::error_code ec;
  for (fs::directory_iterator it(b.dir, fs::directory_options::skip_permission_denied, ec), end; !ec && it != end;
       it.increment(ec)) {
    BrowserEntry e;
    e.name = it->path().filename().string();
    if (e.name.empty() || e.name[0] == '.') continue;
    std::error_code ec2;
    e.directory = it->is_directory(ec2);
    const std::string ext = Lower(it->path().extension().string());
    if (!e.directory && !IsMesh(ext) && ext != ".edm") continue;
    if (!e.directory) e.bytes = it->file_size(ec2);
    b.mesh_files += !e.directory && IsMesh(ext);
    b.entries.push_back(std::move(e));
  }
  if (ec) b.error = b.dir + ": " + ec.message();
  std::sort(b.entries.begin(), b.entries.end(), [](const BrowserEntry& x, const BrowserEntry& y) {
    if (x.directory != y.directory) return x.directory;
    return NaturalLess(x.name, y.name);
  });
}

void Navigate(BrowserState& b, const fs::path& to) {
  std::error_code ec;
  const fs::path canon = fs::weakly_canonical(to, ec);
  b.dir = (ec ? to : canon).string();
  b.typed = b.dir;
  b.selected.clear();
  b.error.clear();
}

void Open(PanelContext& c, const std::string& path) {
  c.requests.open = path;
  c.model.show_browser = false;
}

void Entries(PanelContext& c, BrowserState& b, float height) {
  ImGui::BeginChild("##entries", {0, height}, true);
  if (ImGui::Selectable("..", false, ImGuiSelectableFlags_AllowDoubleClick) && ImGui::IsMouseDoubleClicked(0))
    Navigate(b, fs::path(b.dir).parent_path());
  for (const BrowserEntry& e : b.entries) {
    const std::string label = (e.directory ? "[folder]  " : "") + e.name;
    const bool sel = b.selected == e.name;
    if (ImGui::Selectable(label.c_str(), sel, ImGuiSelectableFlags_AllowDoubleClick)) {
      b.selected = e.name;
      b.typed = (fs::path(b.dir) / e.name).string();  // the path field names what is selected
      if (ImGui::IsMouseDoubleClicked(0)) {
        const fs::path p = fs::path(b.dir) / e.name;
        if (e.directory) Navigate(b, p);
        else Open(c, p.string());
      }
    }
    if (!e.directory) {
      ImGui::SameLine(ImGui::GetWindowContentRegionMax().x - 80);
      ImGui::TextDisabled("%s", FormatBytes(e.bytes).c_str());
    }
  }
  ImGui::EndChild();
}

// The path field's Enter / Go: a folder is listed; a file or a printf pattern is opened, and
// the list moves to its folder with it selected. A path that names nothing is an error, and the
// field goes back to the folder listed, so field and list always agree.
void Go(PanelContext& c, BrowserState& b) {
  std::error_code ec;
  const fs::path p(b.typed);
  if (fs::is_directory(p, ec)) return Navigate(b, p);
  const bool pattern = b.typed.find('%') != std::string::npos;
  if (!pattern && !fs::exists(p, ec)) {
    b.error = "no such file or folder: " + b.typed;
    b.typed = b.dir;
    return;
  }
  const std::string target = b.typed;
  if (fs::is_directory(p.parent_path(), ec)) {
    Navigate(b, p.parent_path());
    if (!pattern) b.selected = p.filename().string(), b.typed = target;
  }
  b.error.clear();
  Open(c, target);
}

void RecentCombo(PanelContext& c, BrowserState& b) {
  const std::vector<std::string>& recent = c.model.recent;
  if (recent.empty()) return;
  ImGui::SetNextItemWidth(-1);
  if (!ImGui::BeginCombo("##recent", "Recent sequences and streams")) return;
  for (const std::string& r : recent)
    if (ImGui::Selectable(r.c_str())) {
      b.typed = r;
      Go(c, b);
    }
  ImGui::EndCombo();
}

}  // namespace

void BrowserGo(PanelContext& c) { Go(c, c.model.browser); }

void DrawFileBrowser(PanelContext& c) {
  if (!c.model.show_browser) return;
  BrowserState& b = c.model.browser;
  if (b.dir.empty()) {  // start beside what is open: its siblings are the likely next sequences
    const fs::path open = c.model.sequence ? fs::path(c.model.sequence->input) : fs::path();
    std::error_code ec;
    Navigate(b, !open.empty() && fs::exists(open, ec) ? open.parent_path() : fs::current_path(ec));
  }
  if (b.typed.empty()) b.typed = b.dir;
  if (b.listed_dir != b.dir) Refresh(b);
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos({0.5f * io.DisplaySize.x, 0.45f * io.DisplaySize.y}, ImGuiCond_Appearing, {0.5f, 0.5f});
  ImGui::SetNextWindowSize({std::min(640.0f, io.DisplaySize.x - 40), std::min(520.0f, io.DisplaySize.y - 60)},
                           ImGuiCond_Appearing);
  if (!ImGui::Begin("Open a sequence or a .edm stream", &c.model.show_browser, ImGuiWindowFlags_NoCollapse)) {
    ImGui::End();
    return;
  }
  ImGui::SetNextItemWidth(-ImGui::CalcTextSize("Go").x - 30);
  bool go = ImGui::InputText("##path", &b.typed, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  go |= ImGui::Button("Go");
  if (go) Go(c, b);
  RecentCombo(c, b);
  if (!b.error.empty()) ImGui::TextColored(theme::kErrorText, "%s", b.error.c_str());
  const float footer = 2 * ImGui::GetFrameHeightWithSpacing() + 4;
  Entries(c, b, std::max(60.0f, ImGui::GetContentRegionAvail().y - footer));
  ImGui::TextDisabled("Double-click a folder to enter it, a file to open it. Folders open as sequences.");
  const bool busy = c.worker.busy();
  ImGui::BeginDisabled(busy || b.mesh_files == 0);
  const std::string here = "Open this folder (" + std::to_string(b.mesh_files) + " frames)";
  if (ImGui::Button(here.c_str())) Open(c, b.dir);
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(busy || b.selected.empty());
  if (ImGui::Button("Open selected")) Open(c, (fs::path(b.dir) / b.selected).string());
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Refresh")) b.listed_dir.clear();
  ImGui::End();
}

}  // namespace edmc::studio
