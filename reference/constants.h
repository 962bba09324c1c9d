#pragma once

#include <numbers>

namespace pbrcheck::ref {

inline constexpr double kPi = std::numbers::pi;

}  // namespace pbrcheck::ref
