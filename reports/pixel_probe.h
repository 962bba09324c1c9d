// render --probe X,Y: everything the shader recorded at one pixel of a recorded frame, printed.
#pragma once

#include <ostream>

#include "render/renderer.h"

namespace pbrcheck::reports {

// Everything the shader recorded at pixel (x, y) of a recorded frame (row 0 at the top).
void printPixelRecord(std::ostream& out, const render::Frame& recorded,
                      const render::Renderer& renderer, int x, int y);

}  // namespace pbrcheck::reports
