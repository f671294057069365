// The look of every view, in one place: sRGB colours chosen together (neutral dark-grey
// background, warm clay material, a cyan accent that stands out against both).
#pragma once

#include <glm/glm.hpp>

namespace edmc::render::palette {

inline constexpr glm::vec3 kBackgroundTop{0.235f, 0.245f, 0.265f};
inline constexpr glm::vec3 kBackgroundBottom{0.105f, 0.110f, 0.120f};
inline constexpr glm::vec3 kMaterial{0.80f, 0.74f, 0.68f};      // default mesh colour (clay)
inline constexpr glm::vec3 kWire{0.10f, 0.10f, 0.11f};          // wireframe overlay
inline constexpr glm::vec3 kAccent{0.15f, 0.78f, 0.95f};        // key nodes
inline constexpr glm::vec3 kHighlight{1.00f, 0.72f, 0.18f};     // selected node / its region
inline constexpr glm::vec3 kWorst{1.00f, 0.20f, 0.85f};         // the frame's worst point (magenta)
// What made a decoded face (the studio's face-origin colours): a refinement's split, a topology
// patch, and the faces the frame deleted (drawn translucent over the rest).
inline constexpr glm::vec3 kRefined{0.42f, 0.80f, 0.36f};       // green
inline constexpr glm::vec3 kPatch{0.30f, 0.50f, 0.95f};         // blue, darker than the key nodes
inline constexpr glm::vec3 kDeleted{0.92f, 0.26f, 0.22f};       // red
inline constexpr glm::vec3 kNoData{0.45f, 0.45f, 0.47f};        // NaN scalars

}  // namespace edmc::render::palette
