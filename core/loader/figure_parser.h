#pragma once
// Reads a <figure> element into a FigureSpec. Every value is plain (numbers are never
// expressions here) and checked: sizes, grid positions inside the grid and not overlapping,
// colors, dash styles, legend and inset corners.

#include "core/loader/figure_spec.h"
#include "core/loader/xml_tree.h"

namespace blocksim {

FigureSpec ParseFigure(const XmlElement& element);

}  // namespace blocksim
