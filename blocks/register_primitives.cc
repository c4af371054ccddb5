#include "blocks/discrete/discrete_filter.h"
#include "blocks/discrete/discrete_integrator.h"
#include "blocks/discrete/discrete_pid.h"
#include "blocks/discrete/discrete_state_space.h"
#include "blocks/discrete/discrete_transfer_function.h"
#include "blocks/discrete/unit_delay.h"
#include "blocks/discrete/zero_order_hold.h"
#include "blocks/math/demux.h"
#include "blocks/math/gain.h"
#include "blocks/math/integrator.h"
#include "blocks/math/mux.h"
#include "blocks/math/pid.h"
#include "blocks/math/product.h"
#include "blocks/math/state_space.h"
#include "blocks/math/sum.h"
#include "blocks/math/transfer_function.h"
#include "blocks/nonlinear/saturation.h"
#include "blocks/nonlinear/sign.h"
#include "blocks/sources/clock.h"
#include "blocks/sources/constant.h"
#include "blocks/sources/gaussian_noise.h"
#include "blocks/sources/ramp.h"
#include "blocks/sources/sine.h"
#include "blocks/sources/step.h"
#include "blocks/standard_blocks.h"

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
}

}  // namespace blocksim
