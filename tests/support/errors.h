// The message of the InputError a call throws: what the tests of bad input compare.
#pragma once

#include <functional>
#include <string>

#include "io/error.h"

namespace pbrcheck::test {

// `f`'s InputError message, or "no error" where it returns.
inline std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace pbrcheck::test
