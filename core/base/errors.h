#pragma once
// The exceptions blocksim throws. Each carries the place it comes from as plain text (a
// "file:line:column" set by the loader, or empty for diagrams built in C++), so that core stays
// independent of the diagram format while every message still names where it was caused.

#include <stdexcept>
#include <string>

namespace blocksim {

// Where a block, connection or parameter was written: "file.xml:12:5", or empty.
struct Origin {
  std::string where;
};

// Base of every blocksim error: what() is "origin: error: message" (or "error: message").
class Error : public std::runtime_error {
 public:
  Error(Origin origin, std::string message);

  const Origin& origin() const { return origin_; }
  const std::string& message() const { return message_; }

 private:
  Origin origin_;
  std::string message_;
};

// A block parameter is unknown, missing, of the wrong kind or out of range.
class ParameterError : public Error {
 public:
  ParameterError(std::string parameter, std::string message, Origin origin = {});
  const std::string& parameter() const { return parameter_; }

 private:
  std::string parameter_;
};

// The diagram cannot be compiled: wiring, widths, units, names, algebraic loops.
class CompileError : public Error {
 public:
  using Error::Error;
};

// The simulation cannot go on: non-finite values, step-size underflow.
class SimulationError : public Error {
 public:
  SimulationError(std::string message, double time);
  double time() const { return time_; }

 private:
  double time_;
};

}  // namespace blocksim
