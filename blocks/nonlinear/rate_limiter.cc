#include "blocks/nonlinear/rate_limiter.h"

#include <algorithm>
#include <cmath>

namespace blocksim {
namespace {

const ParameterTable<RateLimiterSettings>& Table() {
  using S = RateLimiterSettings;
  static const ParameterTable<S> table(
      "RateLimiter",
      {Field("rising", &S::rising, "1/s",
             "the largest rate of change of y (per second, in u's "
             "unit)")
           .Rule(Positive()),
       Field("falling", &S::falling, "1/s", "the smallest rate of change of y, negative")
           .Rule({[](double v) { return v < 0 && std::isfinite(v); }, {}, "must be negative"})});
  return table;
}

// The output at the last major step; NaN time before the first.
struct RateLimiterWorkspace final : Workspace {
  void Reset() override { time = NAN; }
  double time = NAN;
  double output = 0;
};

}  // namespace

RateLimiter::RateLimiter(const RateLimiterSettings& settings)
    : WorkspaceBlock(Table().block_type(), std::type_identity<RateLimiterWorkspace>{}),
      settings_(Table().Check(settings)) {
  u_ = DeclareInput("u");
  DeclareOutput("y", 1, "", Feedthrough::All());
}

BlockType RateLimiter::Describe() {
  return DescribeBlock<RateLimiter>(
      Table(), BlockCategory::kNonlinear, "Follows its input with a bounded rate of change.",
      "y = y_k + clamp(u - y_k, falling (t - t_k), rising (t - t_k)), (t_k, y_k) the output at "
      "the last major step");
}

double RateLimiter::Limited(const Context& context) const {
  const auto& last = context.workspace<RateLimiterWorkspace>();
  const double u = context.input_value(u_);
  if (std::isnan(last.time)) return u;
  const double elapsed = context.time() - last.time;
  return last.output +
         std::clamp(u - last.output, settings_.falling * elapsed, settings_.rising * elapsed);
}

bool RateLimiter::AdvanceMajorStep(const Context& context) const {
  auto& last = context.workspace<RateLimiterWorkspace>();
  last.output = Limited(context);
  last.time = context.time();
  return false;  // y at this time is what it was before; only its reference point moved
}

void RateLimiter::CalcOutput(int, const Context& context, VectorRef output) const {
  output[0] = Limited(context);
}

}  // namespace blocksim
