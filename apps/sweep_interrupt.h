#pragma once
// SIGINT and SIGTERM during a sweep: instead of killing the process, they ask the sweep to stop
// taking runs, so that it can finish the runs in flight and write what finished. The handlers
// only store the signal's number in a lock-free atomic, which is all a handler may safely do.
// They are installed with SA_RESETHAND: a second Ctrl-C finds the default action back and ends
// the process at once, for a user who will not wait for the runs in flight.

namespace blocksim {

class SweepInterrupt {
 public:
  // Installs the handlers; the destructor puts back the ones before. One at a time.
  SweepInterrupt();
  SweepInterrupt(const SweepInterrupt&) = delete;
  SweepInterrupt& operator=(const SweepInterrupt&) = delete;
  ~SweepInterrupt();

  // The signal received since construction, or 0.
  int signal() const;

  // The exit status of a process ended by `signal`, as a shell reports it: 128 + its number
  // (130 for SIGINT, 143 for SIGTERM).
  static int ExitCode(int signal) { return 128 + signal; }
};

}  // namespace blocksim
