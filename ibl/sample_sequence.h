// The sample sequence of every estimator of the bake: Hammersley points (i / N, radical inverse of
// i in base 2), with cos and sin of phi = 2 pi v computed in double and rounded to float once.
// The same floats go to the GPU and to the reference, so both sides draw identical samples.
#pragma once

#include <glm/vec4.hpp>

#include <vector>

namespace pbrcheck::ibl {

// vec4(u, cos phi, sin phi, v) for i = 0 .. count - 1.
std::vector<glm::vec4> hammersleySequence(int count);

}  // namespace pbrcheck::ibl
