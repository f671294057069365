// The studio's look: a dark ImGui style matched to render/palette.h, the UI font, and the few
// colours that carry meaning (I-frames, P-frames, key nodes, the selection).
#pragma once

#include <imgui.h>

namespace edmc::studio {

// Call after ImGui::CreateContext and before the renderer backend builds the font texture.
// `ttf`: use the UI TrueType font when it exists (else ImGui's built-in bitmap font), at `size`
// pixels. Returns the font actually used ("DejaVu Sans 15px" or "ProggyClean 13px").
const char* SetupStudioStyle(bool ttf, float size);
// The presentation layout's caption font (twice the UI font; the UI font if none was loaded).
ImFont* LargeFont();

namespace theme {
inline constexpr ImU32 kIntra = IM_COL32(242, 160, 62, 255);      // I-frames (warm orange)
inline constexpr ImU32 kPredicted = IM_COL32(56, 190, 235, 255);  // P-frames (palette::kAccent)
inline constexpr ImU32 kKeyFrame = IM_COL32(128, 222, 110, 255);  // key frames (the ADMM fit's target)
inline constexpr ImU32 kResidual = IM_COL32(176, 140, 255, 255);  // residual bits (violet)
inline constexpr ImU32 kResidualRd = IM_COL32(150, 220, 120, 255); // the RD plot's residual-step curve
// A P-frame's edits (method.md 7), as render/palette.h colours the faces they made.
inline constexpr ImU32 kRefined = IM_COL32(107, 204, 92, 255);  // palette::kRefined
inline constexpr ImU32 kPatch = IM_COL32(77, 128, 242, 255);    // palette::kPatch
inline constexpr ImU32 kDeleted = IM_COL32(235, 66, 56, 255);   // palette::kDeleted
inline constexpr ImU32 kHighlight = IM_COL32(255, 184, 46, 255);  // selection (palette::kHighlight)
inline constexpr ImU32 kIntraRd = IM_COL32(200, 200, 205, 255);   // Draco all-intra points
inline constexpr ImU32 kRunB = IM_COL32(236, 96, 200, 255);       // run B of a comparison (magenta)
inline constexpr ImU32 kText = IM_COL32(222, 224, 228, 255);
inline constexpr ImU32 kTextDim = IM_COL32(150, 154, 162, 255);
inline constexpr ImU32 kGrid = IM_COL32(255, 255, 255, 22);
inline constexpr ImU32 kAxis = IM_COL32(255, 255, 255, 70);
inline constexpr ImU32 kPlotBg = IM_COL32(22, 23, 26, 255);
inline constexpr ImU32 kOverlayBg = IM_COL32(16, 17, 20, 200);
inline const ImVec4 kErrorText{1.0f, 0.45f, 0.40f, 1.0f};
inline const ImVec4 kDimText{0.59f, 0.61f, 0.64f, 1.0f};
}  // namespace theme

}  // namespace edmc::studio
