#include "blocks/sources/noise_source.h"

#include "core/base/hash64.h"

namespace blocksim {

NoiseSource::NoiseSource(std::string type, std::uint64_t seed, double before,
                         SampleTime sample_time)
    : Block(std::move(type)), stream_key_(Mix64(seed)) {
  DeclareOutput("y", 1, "", Feedthrough::None());
  DeclareDiscreteState(Eigen::Vector2d(before, 0), sample_time, {"value", "count"});
}

void NoiseSource::CalcOutput(int, const Context& context, VectorRef output) const {
  output[0] = context.discrete_state()[0];
}

void NoiseSource::CalcDiscreteUpdate(const Context& context, VectorRef next_state) const {
  const double count = context.discrete_state()[1];
  next_state[0] = Draw(stream_key_, static_cast<std::uint64_t>(count));
  next_state[1] = count + 1;
}

}  // namespace blocksim
