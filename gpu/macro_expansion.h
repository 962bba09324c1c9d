// A bound on what a GLSL source grows to under its macros, checked before the driver's
// preprocessor sees it. A few hundred bytes of `#define`s that each use the one before twice
// expand to 2^22 tokens and take a driver 40 s and 4 GB (issue 13, item 4); the preprocessor runs
// inside glCompileShader, where nothing can stop it but the watchdog's exit. The count follows
// the rules of macro replacement (GLSL 4.60 §3.4, which defers to C99 §6.10.3): an object-like
// macro is replaced by its body, a function-like one by its body with each parameter replaced by
// its argument, itself fully replaced first, and a macro is not replaced again inside its own
// expansion. It is an upper bound in one respect only: `#` and `##`, which GLSL does not have, are
// not treated.
#pragma once

#include <cstdint>
#include <string>

#include "gpu/shader_source.h"

namespace pbrcheck::gpu {

// About 20x the largest shipped program after expansion (render/shaders/frame.frag with its
// includes, 5,788 tokens; tests/macro_expansion_test).
inline constexpr uint64_t kMaxExpandedTokens = uint64_t{1} << 17;

struct MacroExpansion {
  uint64_t tokens = 0;  // the whole source after replacement, saturated at the limit + 1
  std::string worst;    // the macro of the use that grew the most
  std::string where;    // "file:line" of that use
  uint64_t worst_tokens = 0;
};

MacroExpansion measureMacroExpansion(const ShaderSource& source,
                                     uint64_t limit = kMaxExpandedTokens);

// Throws ShaderError naming the file, line and macro when the source expands past `limit`.
void checkMacroExpansion(const ShaderSource& source, uint64_t limit = kMaxExpandedTokens);

}  // namespace pbrcheck::gpu
