#include "bench/fused_figure4.h"

#include <cmath>

namespace blocksim::bench {
namespace {

// The run (diagrams/paper/fig4_disturbance.xml): 1e5 steps, a log row every 10 (1 ms), the
// load torque on from the step that starts at t = 5 s.
constexpr double kStep = 1e-4;
constexpr long kSteps = 100000;
constexpr long kLogEvery = 10;
constexpr long kLoadStep = 50000;
constexpr double kLoadTorque = 2;  // T_ext [N m], load side
constexpr double kReference = 1;   // r [rad/s], on from t = 0

// The motor and drive (Section 6; models/pmdc_drive.xml).
constexpr double kR = 0.1557, kL = 0.82, kKb = 1.185, kKt = 1.1882, kJ = 0.2752, kB = 0.3922;
constexpr double kN = 3, kFc = 1, kVoltageLimit = 12;
// The observers' input gain: they see y = w / N (models/eadrc_*.xml).
constexpr double kB0 = kKt / (kL * kJ * kN);

// SOND, the same for both controllers.
constexpr double kSondA = 0.97893, kSondB = 5.58718, kSondC = 8.38639, kSigma = 26.5;

constexpr double kOmega0 = 35;
// NLESO shape g(x) = K_alpha |x|^alpha sgn(x) + K_beta |x|^beta x, gains beta_i c_i with
// beta = (3, 3 w0, w0^2) (eq. 36).
constexpr double kKAlpha = 0.99927, kAlpha = 0.301361, kKBeta = 0.38, kBetaExponent = 0.305151;
constexpr double kNlesoGain1 = 3 * 0.5, kNlesoGain2 = 3 * kOmega0 * 0.125,
                 kNlesoGain3 = kOmega0 * kOmega0 * 0.0625;
// LESO gains (3 w0, 3 w0^2, w0^3) (eq. 4).
constexpr double kLesoGain1 = 3 * kOmega0, kLesoGain2 = 3 * kOmega0 * kOmega0,
                 kLesoGain3 = kOmega0 * kOmega0 * kOmega0;

// INLSEF gains, one set per controller.
struct Feedback {
  double k11, k12, k21, k22, mu1, mu2, alpha1, alpha2;
};
constexpr Feedback kNlesoFeedback{1.95599, 1.22208, 0.50231,  3.2652,
                                  4.92537, 3.74434, 0.693947, 0.770208};
constexpr Feedback kLesoFeedback{1.76353, 0.719549, 0.762186, 3.04664,
                                 8.69763, 2.35869,  0.688673, 0.644945};

// One loop's states.
enum : int { kZ1, kZ2, kXhat1, kXhat2, kXhat3, kW, kI, kItae, kIsu, kIsuUnlimited, kLoopStates };
constexpr int kStates = 2 * kLoopStates;
using State = std::array<double, kStates>;

struct Loop {
  bool nonlinear_observer;
  const Feedback& feedback;
};
constexpr Loop kNlesoLoop{true, kNlesoFeedback};
constexpr Loop kLesoLoop{false, kLesoFeedback};

// The choices held over a step.
struct Modes {
  double friction;  // sgn(w)
  int limiter;      // +1 upper, -1 lower, 0 through
};

// What the log reads of a loop at a point.
struct Outputs {
  double y, u, v, x3, xhat3;
};

double SignedPower(double e, double exponent) {
  return std::copysign(std::pow(std::abs(e), exponent), e);
}

// k(e) |e|^alpha sgn(e), k(e) = k1 + k2 / (1 + exp(mu e^2)).
double FeedbackTerm(double e, double k1, double k2, double mu, double alpha) {
  return (k1 + k2 / (1 + std::exp(mu * e * e))) * SignedPower(e, alpha);
}

// v = u0 - xhat3 / b0 (eq. 37), u0 from INLSEF on (z1 - xhat1, z2 - xhat2): states only.
double Control(const Loop& loop, const double* s) {
  const Feedback& f = loop.feedback;
  const double u0 = FeedbackTerm(s[kZ1] - s[kXhat1], f.k11, f.k12, f.mu1, f.alpha1) +
                    FeedbackTerm(s[kZ2] - s[kXhat2], f.k21, f.k22, f.mu2, f.alpha2);
  return u0 - s[kXhat3] / kB0;
}

// The choices at a step's start, from its state and the control computed there.
Modes ModesAt(const double* s, double u) {
  const double w = s[kW];
  return {static_cast<double>((w > 0) - (w < 0)),
          u > kVoltageLimit ? 1 : (u < -kVoltageLimit ? -1 : 0)};
}

// One loop's derivatives at (t, s), u = Control(loop, s), with its modes held; writes its
// outputs when asked.
void LoopDerivatives(const Loop& loop, double t, const double* s, double u, const Modes& modes,
                     double load_torque, double* ds, Outputs* outputs) {
  const double y = s[kW] / kN;
  const double v = modes.limiter > 0 ? kVoltageLimit : (modes.limiter < 0 ? -kVoltageLimit : u);

  const double tracking = s[kZ1] - kReference;
  ds[kZ1] = s[kZ2];
  ds[kZ2] = -kSigma * kSigma *
                (kSondA * std::tanh(kSondB * tracking / kSondC) + (1 - kSondA) * tracking) -
            kSigma * s[kZ2];

  const double e = y - s[kXhat1];
  if (loop.nonlinear_observer) {
    const double x = kOmega0 * e;
    const double g =
        kKAlpha * SignedPower(x, kAlpha) + kKBeta * std::pow(std::abs(x), kBetaExponent) * x;
    ds[kXhat1] = s[kXhat2] + kNlesoGain1 * g;
    ds[kXhat2] = s[kXhat3] + kB0 * v + kNlesoGain2 * g;
    ds[kXhat3] = kNlesoGain3 * g;
  } else {
    ds[kXhat1] = s[kXhat2] + kLesoGain1 * e;
    ds[kXhat2] = s[kXhat3] + kB0 * v + kLesoGain2 * e;
    ds[kXhat3] = kLesoGain3 * e;
  }

  const double load = (load_torque + kFc * modes.friction) / kN;
  ds[kW] = (kKt * s[kI] - load - kB * s[kW]) / kJ;
  ds[kI] = (-kR * s[kI] + v - kKb * s[kW]) / kL;

  ds[kItae] = t * std::abs(kReference - y);
  ds[kIsu] = v * v;
  ds[kIsuUnlimited] = u * u;

  if (outputs) {
    const double x3 = (kKt * ds[kI] - kB * ds[kW]) / (kJ * kN) - kB0 * v;
    *outputs = {y, u, v, x3, s[kXhat3]};
  }
}

struct Point {
  double time;
  double load_torque;
  Modes nleso, leso;
};

// Both loops' controls at x: what their modes and derivatives read.
struct Controls {
  double nleso, leso;
};

Controls ControlsAt(const State& x) {
  return {Control(kNlesoLoop, x.data()), Control(kLesoLoop, x.data() + kLoopStates)};
}

void Derivatives(const Point& p, const State& x, const Controls& u, State& dx,
                 Outputs* nleso = nullptr, Outputs* leso = nullptr) {
  LoopDerivatives(kNlesoLoop, p.time, x.data(), u.nleso, p.nleso, p.load_torque, dx.data(), nleso);
  LoopDerivatives(kLesoLoop, p.time, x.data() + kLoopStates, u.leso, p.leso, p.load_torque,
                  dx.data() + kLoopStates, leso);
}

}  // namespace

FusedFigure4::FusedFigure4() {
  const long rows = kSteps / kLogEvery + 1;
  log_.reserve(rows * kLoggedSignals);
  log_times_.reserve(rows);
}

FusedFigure4Result FusedFigure4::Run() {
  log_.clear();
  log_times_.clear();
  State x{};
  x[kXhat1] = x[kLoopStates + kXhat1] = 0.5;  // xhat(0) = (0.5, 0, 0), the plants at rest
  State k1, k2, k3, k4, trial;
  for (long step = 0;; ++step) {
    const double t = step * kStep;
    const Controls u = ControlsAt(x);
    const Point start{t, step >= kLoadStep ? kLoadTorque : 0.0, ModesAt(x.data(), u.nleso),
                      ModesAt(x.data() + kLoopStates, u.leso)};
    if (step % kLogEvery == 0) {
      Outputs nleso, leso;
      Derivatives(start, x, u, k1, &nleso, &leso);
      log_times_.push_back(t);
      for (const double value : {kReference, nleso.y, leso.y, nleso.u, leso.u, nleso.v, leso.v,
                                 nleso.x3, leso.x3, nleso.xhat3, leso.xhat3}) {
        log_.push_back(value);
      }
    } else {
      Derivatives(start, x, u, k1);
    }
    if (step == kSteps) break;
    Point middle = start, end = start;
    middle.time = t + kStep / 2;
    end.time = t + kStep;
    for (int i = 0; i < kStates; ++i) trial[i] = x[i] + kStep / 2 * k1[i];
    Derivatives(middle, trial, ControlsAt(trial), k2);
    for (int i = 0; i < kStates; ++i) trial[i] = x[i] + kStep / 2 * k2[i];
    Derivatives(middle, trial, ControlsAt(trial), k3);
    for (int i = 0; i < kStates; ++i) trial[i] = x[i] + kStep * k3[i];
    Derivatives(end, trial, ControlsAt(trial), k4);
    // The stages added to x one by one, in the order Odeint's rk4 adds them (the engine's
    // stepper): grouped as x + h/6 (k1 + 2 k2 + 2 k3 + k4), the roundings differ, and the SOND
    // then comes to rest exactly on the reference, where tanh returns at once, instead of
    // 3e-14 below it, where the engine's does not: a saving the engine would only get by chance.
    for (int i = 0; i < kStates; ++i) {
      x[i] = x[i] + kStep / 6 * k1[i] + kStep / 3 * k2[i] + kStep / 3 * k3[i] + kStep / 6 * k4[i];
    }
  }
  return {x[kItae], x[kLoopStates + kItae], x[kIsu], x[kLoopStates + kIsu], kSteps};
}

}  // namespace blocksim::bench
