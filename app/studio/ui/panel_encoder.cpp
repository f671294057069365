// The encoder panel: the EncoderSettings fields as widgets (the same struct the CLI flags fill),
// Encode / Cancel, and the worker's progress. Settings are locked while a job runs, so what is
// shown is always what the running job uses.
#include <imgui.h>

#include <algorithm>
#include <string>

#include "app/studio/ui/panels.h"
#include "app/studio/ui/progress_text.h"
#include "app/studio/ui/theme.h"

namespace edmc::studio {

namespace {

void Hint(const char* text) {
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("%s", text);
}

// Node layouts of method.md 5: only uniform sampling exists in the codec so far.
void NodeLayoutCombo() {
  if (ImGui::BeginCombo("Node layout", "Uniform")) {
    ImGui::Selectable("Uniform (farthest point)", true);
    ImGui::Selectable("Optimised (ADMM)", false, ImGuiSelectableFlags_Disabled);
    ImGui::EndCombo();
  }
  Hint("Uniform: farthest-point sampling on the decoded I-frame.\nADMM key-node optimisation (method.md 5) is not in the codec yet.");
}

void Settings(EncoderSettings& s) {
  ImGui::SliderInt("GoF size", &s.gof_size, 1, 60, "%d frames");
  Hint("Frames per group: one Draco I-frame, then GoF - 1 P-frames predicted by deformation.");
  ImGui::Checkbox("All-intra (Draco only)", &s.intra_only);
  Hint("Every frame an I-frame: the baseline the rate-distortion claims are measured against.");
  ImGui::BeginDisabled(s.intra_only);
  NodeLayoutCombo();
  ImGui::SliderInt("Key nodes", &s.nodes, 4, 2000, "%d", ImGuiSliderFlags_Logarithmic);
  Hint("Key nodes per GoF: each P-frame sends one rotation and one translation per node.");
  ImGui::BeginDisabled(true);
  float lambda = 0;
  ImGui::SliderFloat("Lambda", &lambda, 0, 1, "ADMM only");
  ImGui::EndDisabled();
  Hint("The price of one node in the ADMM key-node optimisation (not in the codec yet).");
  ImGui::EndDisabled();
  ImGui::SliderInt("I-frame qp", &s.iframe.qp, 6, 18, "%d bits");
  Hint("Draco position quantisation: step = largest bbox side / (2^qp - 1).");
  if (ImGui::TreeNode("More settings")) {
    ImGui::SliderInt("I-frame level", &s.iframe.level, 0, 10);
    Hint("Draco compression level (10 - speed).");
    ImGui::BeginDisabled(s.intra_only);
    int rt = s.rt_coding == format::RtCoding::kHuffmanFloat ? 0 : 1;
    const char* rt_names[] = {"Huffman float32", "Quantised adaptive"};
    if (ImGui::Combo("R/T coding", &rt, rt_names, 2))
      s.rt_coding = rt == 0 ? format::RtCoding::kHuffmanFloat : format::RtCoding::kQuantizedAdaptive;
    Hint("Huffman over float32 values (the paper), or quantised R, T with an adaptive range coder.");
    ImGui::SliderInt("Binding Q", &s.binding_q, 1, 8, "%d nodes");
    Hint("Nearest nodes that move each vertex (Sumner weights).");
    float drift_percent = 100.0f * s.max_drift_over_diag;
    if (ImGui::SliderFloat("Max drift", &drift_percent, 0.0f, 0.5f, drift_percent > 0 ? "%.3f %% diag" : "off"))
      s.max_drift_over_diag = std::clamp(drift_percent, 0.0f, 50.0f) / 100.0f;
    Hint("Drift control: a P-frame whose RMS error passes this share of the bbox diagonal is sent as an "
         "I-frame, starting a new GoF. Off keeps fixed GoFs, as in the paper.");
    ImGui::EndDisabled();
    ImGui::TreePop();
  }
  s.nodes = std::clamp(s.nodes, 4, 100000);
  s.gof_size = std::max(1, s.gof_size);
}

void Actions(PanelContext& c) {
  const bool busy = c.worker.busy();
  const float w = ImGui::GetContentRegionAvail().x;
  ImGui::BeginDisabled(busy || !c.model.sequence);
  if (ImGui::Button("Encode  (E)", {busy ? w : 0.62f * w, 0})) c.requests.encode = true;
  ImGui::EndDisabled();
  if (!busy) {
    ImGui::SameLine();
    ImGui::BeginDisabled(!c.model.sequence);
    if (ImGui::Button("RD sweep", {-1, 0})) c.requests.rd_sweep = true;
    ImGui::EndDisabled();
    Hint("Encode at several key-node counts and Draco all-intra in the background; see the RD plot.");
    return;
  }
  const std::string text = JobProgressText(c.worker);
  ImGui::ProgressBar(JobFraction(c.worker), {-1, 0}, text.c_str());
  if (ImGui::Button("Cancel", {-1, 0})) c.requests.cancel = true;
}

}  // namespace

void DrawEncoderPanel(PanelContext& c) {
  if (!ImGui::CollapsingHeader("Encoder", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::PushItemWidth(-ImGui::CalcTextSize("I-frame level").x - 12);
  ImGui::BeginDisabled(c.worker.busy());
  Settings(c.model.settings);
  ImGui::EndDisabled();
  ImGui::PopItemWidth();
  Actions(c);
  if (!c.model.messages.empty() && c.model.messages.back().error) {
    ImGui::PushTextWrapPos(0);
    ImGui::TextColored(theme::kErrorText, "%s", c.model.messages.back().text.c_str());
    ImGui::PopTextWrapPos();
  }
  ImGui::Spacing();
}

}  // namespace edmc::studio
