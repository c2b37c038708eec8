// The lab's key codes: GLFW's numbers (a printable key is its upper-case ASCII code), which the
// window gets from GLFW as they are and the page's lab.js makes from KeyboardEvent.code. The lab
// model names keys by these, with no GLFW header (app/lab_app.cpp holds them to GLFW's).
#pragma once

namespace phonglab::keycode {

inline constexpr int kDigit1 = 49;  // '1'..'5': 49..53
inline constexpr int kB = 'B', kC = 'C', kG = 'G', kI = 'I', kK = 'K', kL = 'L', kM = 'M', kN = 'N',
                     kO = 'O', kP = 'P', kR = 'R', kS = 'S', kT = 'T', kV = 'V', kX = 'X';
inline constexpr int kW = 'W', kA = 'A', kD = 'D';
inline constexpr int kSpace = 32;
inline constexpr int kEscape = 256;
inline constexpr int kTab = 258;
inline constexpr int kF1 = 290;
inline constexpr int kF12 = 301;
inline constexpr int kLeftShift = 340, kLeftControl = 341, kRightShift = 344;
// Every code is below this: a face can keep its held keys in an array of this size.
inline constexpr int kKeyCount = 512;
// The modifier bit of Ctrl (GLFW_MOD_CONTROL).
inline constexpr int kModControl = 0x0002;

}  // namespace phonglab::keycode
