#pragma once
// The spread of one kept signal over the runs of a study, sample by sample: the band the runs
// stay within (min, max) and their mean and standard deviation, against time.

#include <string>
#include <vector>

#include "core/signal_log.h"

namespace blocksim {

struct Envelope {
  std::vector<double> time;
  std::vector<double> min;
  std::vector<double> max;
  std::vector<double> mean;
  // The sample standard deviation (divided by runs - 1, as summary.json), NaN for one run.
  std::vector<double> std;
  int runs = 0;
};

// Over the logs that have the signal. The runs of a study share their time grid, and the
// envelope takes its times from the first log; a log with fewer rows cuts every row past its
// end, so that each row has all runs. Throws Error when no log has the signal.
Envelope SignalEnvelope(const std::vector<const SignalLog*>& logs, const std::string& signal);

}  // namespace blocksim
