#pragma once
// Reads a study file (docs/study-format.md) into its StudySpec:
//
//   <study name? diagram seed?>  grid*  samples?  seeds?  keep?
//
// Every number is plain (never an expression: a study is data, and the values written are the
// values run). Everything is checked here, the form of the names included, except what needs
// the diagram loaded: whether the names and signals exist in it. Every error is a
// blocksim::Error at the file:line:column of the element at fault, naming the element and the
// attribute.

#include "core/loader/study_spec.h"
#include "core/loader/xml_source.h"

namespace blocksim {

StudySpec ParseStudy(const XmlSource& source);

}  // namespace blocksim
