// Key codes as the platforms feed them into ImGuiIO::KeysDown (ImGui 1.86 leaves the numbering to
// the backend): GLFW's numbering, which the headless platform uses too, so the key handling is
// one piece of code. Letters are their upper-case ASCII code.
#pragma once

namespace edmc::studio::keys {

inline constexpr int kSpace = 32;
inline constexpr int kMinus = 45;
inline constexpr int kPeriod = 46;
inline constexpr int kEqual = 61;  // the '+' key without shift
inline constexpr int kRightBracket = 93;
inline constexpr int kEscape = 256;
inline constexpr int kEnter = 257;
inline constexpr int kTab = 258;
inline constexpr int kBackspace = 259;
inline constexpr int kDelete = 261;
inline constexpr int kRight = 262;
inline constexpr int kLeft = 263;
inline constexpr int kDown = 264;
inline constexpr int kUp = 265;
inline constexpr int kPageUp = 266;
inline constexpr int kPageDown = 267;
inline constexpr int kHome = 268;
inline constexpr int kEnd = 269;
inline constexpr int kF1 = 290;
inline constexpr int kF12 = 301;
inline constexpr int kKeypadDecimal = 330;  // Blender's "frame selected" key
inline constexpr int kKeypadSubtract = 333;
inline constexpr int kKeypadAdd = 334;
inline constexpr int kLeftShift = 340, kLeftControl = 341, kLeftAlt = 342;
inline constexpr int kRightShift = 344, kRightControl = 345, kRightAlt = 346;

}  // namespace edmc::studio::keys
