#pragma once
// Reads a diagram or model file into its DiagramSpec: checks the elements, their order and
// attributes, parameter names, port reference syntax, log names and figures. Values stay as
// written; evaluating them needs the scope of an instance.
//
// A diagram:  <diagram name>  parameters? simulation? blocks? connections? log? figure*
// A model:    <model name>    parameters? ports? blocks? connections?

#include "core/loader/diagram_spec.h"
#include "core/loader/xml_source.h"

namespace blocksim {

DiagramSpec ParseSpec(const XmlSource& source);

}  // namespace blocksim
