#include "core/base/errors.h"

#include <utility>

namespace blocksim {
namespace {

std::string Format(const Origin& origin, const std::string& message) {
  return origin.where.empty() ? "error: " + message : origin.where + ": error: " + message;
}

}  // namespace

Error::Error(Origin origin, std::string message)
    : std::runtime_error(Format(origin, message)),
      origin_(std::move(origin)),
      message_(std::move(message)) {}

ParameterError::ParameterError(std::string parameter, std::string message, Origin origin)
    : Error(std::move(origin), std::move(message)), parameter_(std::move(parameter)) {}

SimulationError::SimulationError(std::string message, double time)
    : Error({}, std::move(message)), time_(time) {}

}  // namespace blocksim
