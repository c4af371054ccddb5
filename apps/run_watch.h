#pragma once
// Why a run stops before its stop time at the user's request, and the check that stops it: a
// SIGINT or SIGTERM (InterruptSignals) or the end of --timeout. The simulator offers one hook
// into its loop, the progress callback (about every 1 % of the simulated span); RunWatch::Check
// runs there and throws RunStopped, which unwinds out of Simulator::Run with the log kept up to
// the last step.

#include <chrono>
#include <optional>
#include <stdexcept>
#include <string>

#include "apps/interrupt_signals.h"

namespace blocksim {

// How a run ended, as metrics.json's "status" names it.
enum class RunStatus { kOk, kError, kInterrupted, kTimeout };
const char* StatusName(RunStatus status);

class RunStopped : public std::runtime_error {
 public:
  RunStopped(RunStatus status, const std::string& message)
      : std::runtime_error(message), status_(status) {}
  RunStatus status() const { return status_; }

 private:
  RunStatus status_;
};

class RunWatch {
 public:
  // `timeout_seconds`: the wall time a run may take, or none.
  RunWatch(const InterruptSignals& signals, std::optional<double> timeout_seconds)
      : signals_(signals), timeout_seconds_(timeout_seconds) {}

  // Starts the clock of a run's timeout.
  void Start() { start_ = std::chrono::steady_clock::now(); }
  // Throws RunStopped when a signal has arrived or the run's time is up.
  void Check() const;

  // The signal received, or 0.
  int signal() const { return signals_.signal(); }

 private:
  const InterruptSignals& signals_;
  std::optional<double> timeout_seconds_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace blocksim
