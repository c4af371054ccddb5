#pragma once
// The signals a study keeps of each run (<keep signals decimate>): the named columns of the
// run's log, every decimate-th row from the first, written as signals/run-<k>.csv (the form of
// a run's signals.csv) and read back to the same doubles.

#include <filesystem>
#include <string>
#include <vector>

#include "core/base/errors.h"
#include "core/signal_log.h"
#include "core/study/study_definition.h"

namespace blocksim {

// Throws Error at `origin` (the study's <keep>) for a kept signal that is not among `logged`,
// the diagram's logged columns.
void CheckKeptSignals(const Keep& keep, const std::vector<std::string>& logged,
                      const Origin& origin);

// The kept columns of `log`, in the order <keep> lists them; throws as CheckKeptSignals (without
// an origin) for one that `log` lacks.
SignalLog KeptSignals(const SignalLog& log, const Keep& keep);

// dir/signals/run-<index>.csv
std::filesystem::path KeptSignalsPath(const std::filesystem::path& dir, int index);

// A file KeptSignals wrote; throws Error (file:line:column) unless its columns are time and the
// kept signals.
SignalLog ReadKeptSignals(const std::string& path, const Keep& keep);

}  // namespace blocksim
