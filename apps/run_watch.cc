#include "apps/run_watch.h"

#include "core/base/numbers.h"

namespace blocksim {

const char* StatusName(RunStatus status) {
  switch (status) {
    case RunStatus::kOk:
      return "ok";
    case RunStatus::kError:
      return "error";
    case RunStatus::kInterrupted:
      return "interrupted";
    case RunStatus::kTimeout:
      return "timeout";
  }
  return "error";
}

void RunWatch::Check() const {
  if (const int signal = signals_.signal()) {
    throw RunStopped(RunStatus::kInterrupted, "interrupted by " + InterruptSignals::Name(signal));
  }
  if (!timeout_seconds_) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (elapsed > *timeout_seconds_) {
    throw RunStopped(RunStatus::kTimeout,
                     "stopped by --timeout after " + FormatNumber(*timeout_seconds_) + " s");
  }
}

}  // namespace blocksim
