#pragma once
// SIGINT and SIGTERM during a run or a sweep: instead of killing the process, they ask it to stop
// (a run at its next progress check, a sweep before its next run), so that it can write what it
// has, marked as partial. The handlers only store the signal's number in a lock-free atomic,
// which is all a handler may safely do.
// They are installed with SA_RESETHAND: a second Ctrl-C finds the default action back and ends
// the process at once, for a user who will not wait.

#include <string>

namespace blocksim {

class InterruptSignals {
 public:
  // Installs the handlers; the destructor puts back the ones before. One at a time.
  InterruptSignals();
  InterruptSignals(const InterruptSignals&) = delete;
  InterruptSignals& operator=(const InterruptSignals&) = delete;
  ~InterruptSignals();

  // The signal received since construction, or 0.
  int signal() const;

  // The exit status of a process ended by `signal`, as a shell reports it: 128 + its number
  // (130 for SIGINT, 143 for SIGTERM).
  static int ExitCode(int signal) { return 128 + signal; }

  // "SIGINT", "SIGTERM", else "signal <n>".
  static std::string Name(int signal);
};

}  // namespace blocksim
