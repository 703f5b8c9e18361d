#pragma once
/// \file
/// The mathematical constants rrl spells once: every layer reads π from here.

namespace rrl {

inline constexpr double kPi = 3.14159265358979323846;

}  // namespace rrl
