#include "blocks/discrete/discrete_filter.h"
#include "blocks/discrete/discrete_integrator.h"
#include "blocks/discrete/discrete_pid.h"
#include "blocks/discrete/discrete_state_space.h"
#include "blocks/discrete/discrete_transfer_function.h"
#include "blocks/discrete/unit_delay.h"
#include "blocks/discrete/zero_order_hold.h"
#include "blocks/math/abs.h"
#include "blocks/math/demux.h"
#include "blocks/math/fcn.h"
#include "blocks/math/gain.h"
#include "blocks/math/integrator.h"
#include "blocks/math/math_function.h"
#include "blocks/math/min_max.h"
#include "blocks/math/mux.h"
#include "blocks/math/pid.h"
#include "blocks/math/product.h"
#include "blocks/math/state_space.h"
#include "blocks/math/sum.h"
#include "blocks/math/transfer_function.h"
#include "blocks/math/transport_delay.h"
#include "blocks/nonlinear/backlash.h"
#include "blocks/nonlinear/compare.h"
#include "blocks/nonlinear/dead_zone.h"
#include "blocks/nonlinear/logical_operator.h"
#include "blocks/nonlinear/quantizer.h"
#include "blocks/nonlinear/rate_limiter.h"
#include "blocks/nonlinear/relay.h"
#include "blocks/nonlinear/saturation.h"
#include "blocks/nonlinear/sign.h"
#include "blocks/nonlinear/switch.h"
#include "blocks/sources/chirp.h"
#include "blocks/sources/clock.h"
#include "blocks/sources/constant.h"
#include "blocks/sources/from_file.h"
#include "blocks/sources/gaussian_noise.h"
#include "blocks/sources/pulse.h"
#include "blocks/sources/ramp.h"
#include "blocks/sources/signal.h"
#include "blocks/sources/sine.h"
#include "blocks/sources/step.h"
#include "blocks/sources/uniform_noise.h"
#include "blocks/standard_blocks.h"
#include "blocks/tables/lookup_1d.h"
#include "blocks/tables/lookup_2d.h"

namespace blocksim {

void RegisterPrimitiveBlocks(BlockRegistry& registry) {
  registry.Add(Constant::Describe());
  registry.Add(Step::Describe());
  registry.Add(Clock::Describe());
  registry.Add(Ramp::Describe());
  registry.Add(Sine::Describe());
  registry.Add(GaussianNoise::Describe());
  registry.Add(Gain::Describe());
  registry.Add(Sum::Describe());
  registry.Add(Product::Describe());
  registry.Add(Integrator::Describe());
  registry.Add(StateSpace::Describe());
  registry.Add(TransferFunction::Describe());
  registry.Add(Mux::Describe());
  registry.Add(Demux::Describe());
  registry.Add(Saturation::Describe());
  registry.Add(Sign::Describe());
  registry.Add(ZeroOrderHold::Describe());
  registry.Add(UnitDelay::Describe());
  registry.Add(DiscreteIntegrator::Describe());
  registry.Add(DiscreteStateSpace::Describe());
  registry.Add(DiscreteTransferFunction::Describe());
  registry.Add(DiscreteFilter::Describe());
  registry.Add(Pid::Describe());
  registry.Add(DiscretePid::Describe());
  registry.Add(Pulse::Describe());
  registry.Add(Chirp::Describe());
  registry.Add(UniformNoise::Describe());
  registry.Add(Signal::Describe());
  registry.Add(FromFile::Describe());
  registry.Add(Fcn::Describe());
  registry.Add(MathFunction::Describe());
  registry.Add(Abs::Describe());
  registry.Add(MinMax::Describe());
  registry.Add(TransportDelay::Describe());
  registry.Add(Switch::Describe());
  registry.Add(Relay::Describe());
  registry.Add(DeadZone::Describe());
  registry.Add(RateLimiter::Describe());
  registry.Add(Backlash::Describe());
  registry.Add(Quantizer::Describe());
  registry.Add(Compare::Describe());
  registry.Add(LogicalOperator::Describe());
  registry.Add(Lookup1D::Describe());
  registry.Add(Lookup2D::Describe());
}

}  // namespace blocksim
