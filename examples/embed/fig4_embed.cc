// The paper's Fig. 4 experiment built in C++ against an installed blocksim: a PMDC motor under
// EADRC (SOND + INLSEF + extended state observer + the control law of eq. (37)), a +-12 V
// limiter, a unit speed step at t = 0 and a 2 N*m load step at t = 5 s, integrated for 10 s
// with RK4 (h = 1e-4). It runs the loop once with the NLESO and once with the LESO and prints
// the indices next to the paper's values.
//
// EnergyMeter below is a block of this program's own, wired in beside the library's blocks.

#include <cstdio>
#include <string>

#include "blocks/adrc/adrc_law.h"
#include "blocks/adrc/inlsef.h"
#include "blocks/adrc/leso.h"
#include "blocks/adrc/nleso.h"
#include "blocks/adrc/sond.h"
#include "blocks/plants/pmdc_motor.h"
#include "blocks/indices/isu.h"
#include "blocks/indices/itae.h"
#include "blocks/standard_blocks.h"
#include "core/compiled_model.h"
#include "core/simulator.h"

namespace {

using namespace blocksim;

// The electrical energy the motor draws: E = int v i dt [J].
class EnergyMeter final : public Block {
 public:
  EnergyMeter() : Block("EnergyMeter") {
    DeclareInput("v", 1, "V");
    DeclareInput("i", 1, "A");
    DeclareOutput("E", 1, "J", Feedthrough::None());
    DeclareContinuousState(Eigen::VectorXd::Zero(1), {"E"});
  }

  void CalcOutput(int, const Context& context, VectorRef output) const override {
    output[0] = context.continuous_state()[0];
  }
  void CalcDerivatives(const Context& context, VectorRef derivatives) const override {
    derivatives[0] = context.input_value(0) * context.input_value(1);
  }
};

enum class Observer { kNleso, kLeso };

Diagram BuildFig4(Observer observer) {
  Diagram d("fig4_disturbance");
  // Sources and the limiter are the engine's primitives, built by type name.
  const BlockRegistry& registry = StandardBlocks();
  d.Add("r", registry.Make("Step", {{"time", 0.0}, {"before", 0.0}, {"after", 1.0}}));
  d.Add("load", registry.Make("Step", {{"time", 5.0}, {"before", 0.0}, {"after", 2.0}}));
  d.Add("limiter", registry.Make("Saturation", {{"lower", -12.0}, {"upper", 12.0}}));

  // The ADRC blocks, with the paper's parameters (Section 6) as their defaults.
  d.Add<Sond>("td", SondSettings{});
  d.Add<AdrcLaw>("law", AdrcLawSettings{});
  d.Add<PmdcMotor>("motor", PmdcMotorSettings{});
  if (observer == Observer::kNleso) {
    NlesoSettings eso;
    eso.x0 = {0.5, 0, 0};  // the paper's peaking test: xhat1(0) = 0.5
    d.Add<Nleso>("eso", eso);
    d.Add<Inlsef>("sef", InlsefSettings{});
  } else {
    d.Add<Leso>("eso", LesoSettings{.x0 = {0.5, 0, 0}});
    d.Add<Inlsef>("sef", InlsefSettings{.k11 = 1.76353,
                                        .k12 = 0.719549,
                                        .k21 = 0.762186,
                                        .k22 = 3.04664,
                                        .mu1 = 8.69763,
                                        .mu2 = 2.35869,
                                        .alpha1 = 0.688673,
                                        .alpha2 = 0.644945});
  }
  d.Add<Itae>("itae");
  d.Add<Isu>("isu");
  d.Add<EnergyMeter>("meter");

  d.Connect("r.y", "td.r");
  d.Connect("td.z1", "sef.z1");
  d.Connect("td.z2", "sef.z2");
  d.Connect("eso.xhat", "sef.xhat");
  d.Connect("sef.u0", "law.u0");
  d.Connect("eso.xhat", "law.xhat");
  d.Connect("law.u", "limiter.u");
  d.Connect("limiter.y", "motor.v");
  d.Connect("load.y", "motor.T_ext");
  d.Connect("motor.y", "eso.y");
  d.Connect("limiter.y", "eso.u");  // the observer sees what the motor receives
  d.Connect("r.y", "itae.r");
  d.Connect("motor.y", "itae.y");
  d.Connect("limiter.y", "isu.u");
  d.Connect("limiter.y", "meter.v");
  d.Connect("motor.i", "meter.i");
  return d;
}

void Run(Observer observer, double paper_itae, double paper_isu) {
  CompiledModel model = CompiledModel::Compile(BuildFig4(observer));
  SimulatorConfig config;
  config.solver = "rk4";
  config.stop = 10;
  config.step = 1e-4;
  Simulator simulator(model, config, {});
  const RunStats stats = simulator.Run();
  const auto value = [&](const std::string& port) {
    return simulator.SignalValue(model.FindSignal(port));
  };
  std::printf(
      "EADRC-%s: ITAE = %.6f (paper %.6f), ISU = %.5f (paper %.5f), energy drawn = "
      "%.3f J, %ld steps, %ld located events\n",
      observer == Observer::kNleso ? "NLESO" : "LESO ", value("itae.J"), paper_itae, value("isu.J"),
      paper_isu, value("meter.E"), stats.steps, stats.events);
}

}  // namespace

int main() {
  try {
    Run(Observer::kNleso, 0.485433, 161.60068);
    Run(Observer::kLeso, 2.238968, 172.92265);
  } catch (const blocksim::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
