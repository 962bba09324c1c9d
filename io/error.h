// Errors a user can act on: a bad file, a bad argument, a missing GPU. The CLI prints the message
// (which names the file and the problem) and exits with 2; 1 is kept for a check that fails.
#pragma once

#include <stdexcept>
#include <string>

namespace pbrcheck {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr int kExitPass = 0;
inline constexpr int kExitCheckFailed = 1;
inline constexpr int kExitInputError = 2;

}  // namespace pbrcheck
