#pragma once
// The study's varied and seeded names checked against its diagram before any run: each is
// loaded alone, at the value the study's first run gives it, so that a name the diagram lacks
// (or a value its block refuses) is one error at the study's <parameter> element, not the same
// failure in every run of the sweep.

#include "core/block_registry.h"
#include "core/loader/diagram_source.h"
#include "core/loader/study_spec.h"

namespace blocksim {

// Throws Error at the <parameter> element of the first name whose load fails, with the
// loader's message.
void CheckVariedParameters(const StudySpec& spec, const DiagramSource& source,
                           const BlockRegistry& registry);

}  // namespace blocksim
