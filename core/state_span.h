#pragma once
// A run of contiguous elements of the continuous-state vector: the states of one part of a
// model, or of the whole. Standard C++ only, as stepper.h includes it (see there).

namespace blocksim {

struct StateSpan {
  int offset;
  int size;
};

}  // namespace blocksim
