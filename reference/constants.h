#pragma once

#include <numbers>

namespace pbrcheck::ref {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kInvPi = std::numbers::inv_pi;  // a shader's 1.0 / PI literal

}  // namespace pbrcheck::ref
