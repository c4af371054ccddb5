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
#include "blocks/indices/isu.h"
#include "blocks/indices/itae.h"
#include "blocks/plants/pmdc_motor.h"
#include "blocks/standard_blocks.h"
#include "core/compiled_model.h"
#include "core/simulator.h"

namespace {

using namespace blocksim;

// The electrical energy the motor draws: E = int v i dt [J].
class EnergyMeter final : public Block {
 public:
  EnergyMeter()
      : Block("EnergyMeter"), v_(DeclareInput("v", 1, "V")), i_(DeclareInput("i", 1, "A")) {
    DeclareOutput("E", 1, "J", Feedthrough::None());
    DeclareContinuousState(Eigen::VectorXd::Zero(1), {"E"});
  }

  void CalcOutput(int, const Context& context, VectorRef output) const override {
    output[0] = context.continuous_state()[0];
  }
  void CalcDerivatives(const Context& context, VectorRef derivatives) const override {
    derivatives[0] = context.input_value(v_) * context.input_value(i_);
  }

 private:
  int v_;
  int i_;
};

enum class Observer { kNleso, kLeso };

Diagram BuildFig4(Observer observer) {
  Diagram d("fig4_disturbance");
  // Sources and the limiter are the engine's primitives, built by type name.
  const BlockRegistry& registry = StandardBlocks();
  d.Add("r", registry.Make("Step", {{"time", 0.0}, {"before", 0.0}, {"after", 1.0}}));
  d.Add("load", registry.Make("Step", {{"time", 5.0}, {"before", 0.0}, {"after", 2.0}}));
  d.Add("limiter", registry.Make("Saturation", {{"lower", -12.0}, {"upper", 12.0}}));

  // The ADRC blocks with the paper's parameters (Section 6): library blocks have no plant or
  // controller of their own to default to.
  PmdcMotorSettings motor;
  static_cast<PmdcConstants&>(motor) = {
      .R = 0.1557, .L = 0.82, .Kb = 1.185, .Kt = 1.1882, .J = 0.2752, .b = 0.3922, .N = 3};
  motor.Fc = 1;
  const double b0 = motor.InputGain();
  motor.b0 = b0;
  d.Add<PmdcMotor>("motor", motor);
  d.Add<Sond>("td", SondSettings{.a = 0.97893, .b = 5.58718, .c = 8.38639, .sigma = 26.5});
  d.Add<AdrcLaw>("law", AdrcLawSettings{.b0 = b0});
  if (observer == Observer::kNleso) {
    NlesoSettings eso;
    eso.w0 = 35;
    eso.b0 = b0;
    eso.x0 = {0.5, 0, 0};  // the paper's peaking test: xhat1(0) = 0.5
    eso.c = {0.5, 0.125, 0.0625};
    eso.K_alpha = 0.99927;
    eso.alpha = 0.301361;
    eso.K_beta = 0.38;
    eso.beta_exponent = 0.305151;
    d.Add<Nleso>("eso", eso);
    d.Add<Inlsef>("sef", InlsefSettings{.k11 = 1.95599,
                                        .k12 = 1.22208,
                                        .k21 = 0.50231,
                                        .k22 = 3.2652,
                                        .mu1 = 4.92537,
                                        .mu2 = 3.74434,
                                        .alpha1 = 0.693947,
                                        .alpha2 = 0.770208});
  } else {
    d.Add<Leso>("eso", LesoSettings{.w0 = 35, .b0 = b0, .x0 = {0.5, 0, 0}});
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
