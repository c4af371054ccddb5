#include "blocks/adrc/adrc_law.h"
#include "blocks/adrc/discrete_leso.h"
#include "blocks/adrc/discrete_nleso.h"
#include "blocks/adrc/discrete_sond.h"
#include "blocks/adrc/fhan_td.h"
#include "blocks/adrc/han_eso.h"
#include "blocks/adrc/inlsef.h"
#include "blocks/adrc/leso.h"
#include "blocks/adrc/linear_td.h"
#include "blocks/adrc/nleso.h"
#include "blocks/adrc/nlsef.h"
#include "blocks/adrc/sond.h"
#include "blocks/indices/iae.h"
#include "blocks/indices/ise.h"
#include "blocks/indices/isu.h"
#include "blocks/indices/itae.h"
#include "blocks/plants/pmdc_motor.h"
#include "blocks/plants/pmdc_motor_brunovsky.h"
#include "blocks/standard_blocks.h"

namespace blocksim {

void RegisterAdrcBlocks(BlockRegistry& registry) {
  registry.Add(PmdcMotor::Describe());
  registry.Add(PmdcMotorBrunovsky::Describe());
  registry.Add(Sond::Describe());
  registry.Add(LinearTd::Describe());
  registry.Add(FhanTd::Describe());
  registry.Add(Inlsef::Describe());
  registry.Add(Nlsef::Describe());
  registry.Add(Leso::Describe());
  registry.Add(Nleso::Describe());
  registry.Add(HanEso::Describe());
  registry.Add(AdrcLaw::Describe());
  registry.Add(Itae::Describe());
  registry.Add(Iae::Describe());
  registry.Add(Ise::Describe());
  registry.Add(Isu::Describe());
  registry.Add(DiscreteSond::Describe());
  registry.Add(DiscreteLeso::Describe());
  registry.Add(DiscreteNleso::Describe());
}

}  // namespace blocksim
