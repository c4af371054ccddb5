#pragma once
// The painter turns a laid-out figure into canvas calls. It makes no layout decisions: every
// position comes from the FigureLayout, only the snapping of one-pixel lines happens here.

#include "renderer/canvas.h"
#include "renderer/layout.h"

namespace blocksim::renderer {

void Paint(const FigureLayout& layout, Canvas& canvas);

}  // namespace blocksim::renderer
