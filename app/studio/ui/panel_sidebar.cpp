// The left column: encoder settings, the statistics (of the sequence and the result), display
// options, the selected node, as collapsible sections in one scrolled window, and the last messages at the end.
#include <imgui.h>

#include "app/studio/ui/panels.h"
#include "app/studio/ui/theme.h"

namespace edmc::studio {

namespace {

void Messages(PanelContext& c) {
  if (!ImGui::CollapsingHeader("Messages")) return;
  const auto& m = c.model.messages;
  if (m.empty()) ImGui::TextDisabled("none");
  // Newest first, the last few: the full history is on stderr for errors.
  for (size_t i = m.size(), shown = 0; i-- > 0 && shown < 8; ++shown) {
    ImGui::PushTextWrapPos(0);
    ImGui::TextColored(m[i].error ? theme::kErrorText : theme::kDimText, "%s", m[i].text.c_str());
    ImGui::PopTextWrapPos();
  }
}

}  // namespace

void DrawSidebar(PanelContext& c) {
  if (BeginFixedWindow("##sidebar", c.layout.sidebar)) {
    // The drift section above the fold at 1600x900: it is where "where does the error come
    // from" is answered; display options are set once and then closed.
    DrawEncoderPanel(c);
    DrawRunsPanel(c);
    DrawDriftPanel(c);
    DrawStatsPanel(c);
    DrawDisplayPanel(c);
    DrawNodePanel(c);
    Messages(c);
  }
  ImGui::End();
}

}  // namespace edmc::studio
