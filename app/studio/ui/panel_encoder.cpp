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

using Layout = EncoderSettings::NodeLayout;
using Residual = EncoderSettings::Residual;

// Node layouts of method.md 5; the ADMM optimiser's own fields only while it is chosen.
void NodeLayoutFields(EncoderSettings& s) {
  int layout = int(s.node_layout);
  const char* names[] = {"Uniform", "Simplify", "Optimised (ADMM)"};
  if (ImGui::Combo("Node layout", &layout, names, 3)) s.node_layout = Layout(layout);
  Hint("Uniform: farthest-point sampling on the decoded I-frame.\n"
       "Simplify: the vertices of a mesh simplification to N vertices.\n"
       "Optimised (ADMM): the fewest, best-placed nodes that predict the GoF's key frame (method.md 5):\n"
       "4-20% less error than Uniform at 100-200 nodes on the shared captures (one exception), for\n"
       "about 1.5x a GoF's encode time (7 s on a 20k-vertex frame, one thread).");
  ImGui::SliderInt("Key nodes", &s.nodes, 4, 2000, "%d", ImGuiSliderFlags_Logarithmic);
  Hint(s.node_layout == Layout::kAdmm ? "ADMM: the target count (it stops there unless Lambda stops it first)."
                                      : "Key nodes per GoF: each P-frame sends one rotation and one translation per node.");
  if (s.node_layout != Layout::kAdmm) return;
  ImGui::InputDouble("Lambda", &s.lambda, 0, 0, "%.4g");
  s.lambda = std::max(0.0, s.lambda);
  Hint("The price of one node (squared scene units over its region): the optimiser stops when every\n"
       "removal costs more, so the node count follows the content. 0 = stop at Key nodes.");
  int schedule = int(s.admm.schedule);
  const char* schedules[] = {"Balanced", "Fine", "Single (paper)"};
  if (ImGui::Combo("Refit schedule", &schedule, schedules, 3)) s.admm.schedule = AdmmSettings::Schedule(schedule);
  Hint("Nodes go one at a time, each priced on the current fit; the fit itself is redone (a P-step)\n"
       "after every 25% of the nodes while more than twice the target are left, then every 10% (Balanced),\n"
       "every 2% (Fine, ~8x slower), or after every node (Single, the paper's; slowest). Balanced measured\n"
       "as good as Fine or better (docs/results.md, issue 17).");
  int key = int(s.key_frame);
  const char* keys[] = {"Middle of the GoF", "Farthest from the I-frame"};
  if (ImGui::Combo("Key frame", &key, keys, 2)) s.key_frame = EncoderSettings::KeyFrame(key);
  Hint("The frame the nodes are fitted to, from the decoded I-frame (marked on the timeline).");
}

// Residuals along the normals (method.md 7) and the quality target.
void ResidualFields(EncoderSettings& s) {
  int mode = int(s.residual);
  const char* names[] = {"Off (paper)", "Auto (I-frame step)", "Step"};
  if (ImGui::Combo("Residual", &mode, names, 3)) {
    s.residual = Residual(mode);
    if (s.residual == Residual::kStep && !(s.residual_step_over_diag > 0)) s.residual_step_over_diag = 0.0005f;
  }
  Hint("Per-vertex corrections along the normal after each prediction, so P-frames do not drift.\n"
       "Auto: the I-frames' quantisation step; Step: a step relative to the bbox diagonal.");
  if (s.residual == Residual::kStep) {
    float percent = 100.0f * s.residual_step_over_diag;
    if (ImGui::InputFloat("Step % diag", &percent, 0, 0, "%.3g") && percent > 0)
      s.residual_step_over_diag = std::clamp(percent, 1e-4f, 9.0f) / 100.0f;
    Hint("The residual quantisation step as a share of the bbox diagonal (0.05 % = 5e-4):\n"
         "smaller steps cost more bits and lower the error.");
  }
  ImGui::BeginDisabled(s.residual == Residual::kOff);
  bool target = s.max_error_over_diag > 0 && s.residual != Residual::kOff;
  if (ImGui::Checkbox("Quality target", &target)) s.max_error_over_diag = target ? 0.0005f : 0.0f;
  Hint("--max-error: every frame's symmetric RMS stays at most this share of the bbox diagonal;\n"
       "the encoder picks residual steps, I-frames and the I-frame qp. Needs residuals.");
  if (target) {
    ImGui::SameLine();
    float percent = 100.0f * s.max_error_over_diag;
    ImGui::SetNextItemWidth(-ImGui::CalcTextSize("% diag").x - 8);
    if (ImGui::InputFloat("% diag##max_error", &percent, 0, 0, "%.3g") && percent > 0)
      s.max_error_over_diag = std::clamp(percent, 1e-4f, 9.0f) / 100.0f;
  }
  ImGui::EndDisabled();
  if (s.residual == Residual::kOff) s.max_error_over_diag = 0;
}

// Reconstructions that follow the capture (method.md 7): refinement, deleted faces and patches,
// each sent where D + lambda R says it pays (Auto), everywhere found (Always) or never (Off):
// the CLI's --refine, --patches, --patch-threshold and --delete-threshold.
void EditFields(EncoderSettings& s) {
  int patches = !s.patches ? 0 : s.patches_always ? 2 : 1;
  const char* modes[] = {"Off", "Auto (RD)", "Always"};
  if (ImGui::Combo("Patches", &patches, modes, 3)) s.patches = patches > 0, s.patches_always = patches == 2;
  Hint("--patches: P-frames may delete faces that lie off the source (bridges between limbs) and add\n"
       "patches of source surface the reconstruction does not cover (new topology, coded with Draco).\n"
       "Auto: where they pay for their bits; Always: wherever found.");
  if (s.patches) {
    // Auto (0) shows the value the qp gives; typing a value makes it explicit.
    float percent = 100.0f * s.PatchThreshold();
    if (ImGui::InputFloat(s.patch_threshold_over_diag > 0 ? "Threshold %" : "Threshold % (auto)", &percent, 0, 0,
                          "%.3g") && percent > 0)
      s.patch_threshold_over_diag = std::clamp(percent, 1e-4f, 10.0f) / 100.0f;
    Hint("--patch-threshold, in % of the bbox diagonal: source surface farther than this from the\n"
         "reconstruction is uncovered and patched (auto: 0.12 % at qp 11, / sqrt(2) per qp above).");
    float del = 100.0f * s.DeleteThreshold();
    if (ImGui::InputFloat(s.delete_threshold_over_diag > 0 ? "Delete %" : "Delete % (auto)", &del, 0, 0, "%.3g") &&
        del > 0)
      s.delete_threshold_over_diag = std::clamp(del, 1e-4f, 10.0f) / 100.0f;
    Hint("--delete-threshold, in % of the bbox diagonal: reconstructed faces whose centroid is farther\n"
         "than this from the source are off it and deleted (auto: 0.2 % at qp 11, / sqrt(2) per qp above).");
  }
  int refine = s.refine_levels <= 0 ? 0 : s.refine_always ? 2 : 1;
  if (ImGui::Combo("Refine", &refine, modes, 3)) {
    s.refine_always = refine == 2;
    if (refine == 0) s.refine_levels = 0;
    else if (s.refine_levels <= 0) s.refine_levels = EncoderSettings{}.refine_levels;
  }
  Hint("--refine: P-frames may split edges (midpoint subdivision with displacements) where the\n"
       "reconstruction is too coarse for the capture. Auto: where it pays; Always: wherever found.");
  if (s.refine_levels > 0) {
    ImGui::SliderInt("Refine levels", &s.refine_levels, 1, 4);
    Hint("--refine N: at most N levels of subdivision of a face.");
  }
  if (refine == 0) s.refine_always = false;
  if (!s.patches) s.patches_always = false;
}

void MoreSettings(EncoderSettings& s) {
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
  ImGui::SliderInt("Node reuse", &s.node_reuse, 0, 10, s.node_reuse > 1 ? "%d GoFs" : "off");
  Hint("A GoF may take the previous GoF's nodes (no indices sent, no optimisation), for up to this\n"
       "many GoFs in a row; with ADMM only while they predict the key frame nearly as well.");
  ImGui::Checkbox("Mode decision", &s.mode_decision);
  Hint("With residuals: a P-frame that would cost more than an I-frame at its quality becomes one.");
  float drift_percent = 100.0f * s.max_drift_over_diag;
  if (ImGui::SliderFloat("Max drift", &drift_percent, 0.0f, 0.5f, drift_percent > 0 ? "%.3f %% diag" : "off"))
    s.max_drift_over_diag = std::clamp(drift_percent, 0.0f, 50.0f) / 100.0f;
  Hint("Drift control: a P-frame whose RMS error passes this share of the bbox diagonal is sent as an "
       "I-frame, starting a new GoF. Off keeps fixed GoFs, as in the paper.");
  ImGui::EndDisabled();
}

void Settings(EncoderSettings& s) {
  ImGui::SliderInt("GoF size", &s.gof_size, 1, 60, "%d frames");
  Hint("Frames per group: one Draco I-frame, then GoF - 1 P-frames predicted by deformation.");
  ImGui::Checkbox("All-intra (Draco only)", &s.intra_only);
  Hint("Every frame an I-frame: the baseline the rate-distortion claims are measured against.");
  ImGui::BeginDisabled(s.intra_only);
  NodeLayoutFields(s);
  ResidualFields(s);
  EditFields(s);
  ImGui::EndDisabled();
  ImGui::SliderInt("I-frame qp", &s.iframe.qp, 6, 18, "%d bits");
  Hint("Draco position quantisation: step = largest bbox side / (2^qp - 1).");
  if (ImGui::TreeNode("More settings")) {
    MoreSettings(s);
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
  const std::string text = FitText(JobProgressTexts(c.worker), w - 2 * ImGui::GetStyle().FramePadding.x - 8);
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
