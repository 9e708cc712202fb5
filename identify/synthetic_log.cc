#include "identify/synthetic_log.h"

#include <fmt/format.h>

#include "base/input_error.h"
#include "base/seeds.h"
#include "core/random.h"
#include "io/run_csv.h"

namespace twbmr {
namespace {

// The logged value of channel c of a state.
double LoggedValue(const State& s, int c) {
  constexpr int kStateIndex[kNumLogChannels] = {kX, kY, kBeta, kAlpha, kV, kAlphaDot, kBetaDot};
  return s[kStateIndex[c]];
}

}  // namespace

LogData MakeSyntheticLog(const PlantParams& nominal, const Gains& gains, const Scenario& scenario, const LogSpec& spec) {
  if (scenario.sensors.present && spec.noise_given) {
    throw InputError(fmt::format("log.noise: scenario {} has sensors, and the log holds what they handed the controller "
                                 "(their noise, bias and delay); log.noise is for a scenario without sensors",
                                 scenario.name));
  }
  if (!(spec.jitter < scenario.controller.Ts / 2)) {
    throw InputError(fmt::format("log.jitter: must be below half the sample period ({} s), so that time increases; got {}",
                                 scenario.controller.Ts / 2, spec.jitter));
  }
  Scenario sc = scenario;
  sc.clock = {spec.jitter, LogClockSeed(spec.seed)};
  RunSummary summary;
  const std::vector<Sample> rows = RecordRun(nominal, gains, sc, &summary);
  if (Failed(summary.outcome)) {
    throw InputError(fmt::format("scenario {}: the run ended ({}) at t = {} s; a log needs a run that stays up",
                                 sc.name, OutcomeName(summary.outcome), summary.t_end));
  }
  LogData log;
  log.has_pose = true;
  log.Ts = sc.controller.Ts;
  std::vector<double>* channels[kNumLogChannels] = {&log.x, &log.y, &log.beta, &log.alpha,
                                                    &log.v, &log.alpha_dot, &log.beta_dot};
  SplitMix64 rng(LogNoiseSeed(spec.seed));
  for (const Sample& row : rows) {
    log.t.push_back(row.t);
    for (int c = 0; c < kNumLogChannels; ++c) {
      // A robot logs what its sensors handed the controller; without sensors,
      // logging sensors of their own measure the true state.
      channels[c]->push_back(sc.sensors.present ? LoggedValue(row.seen, c)
                                                : LoggedValue(row.s, c) + spec.noise.sigma[c] * rng.Normal());
    }
    // An outlier: one channel of this sample spiked, sign at random.
    if (spec.outlier_fraction > 0 && rng.Uniform() < spec.outlier_fraction) {
      const int c = static_cast<int>(rng.Next() % kNumLogChannels);
      const double sign = rng.Uniform() < 0.5 ? -1.0 : 1.0;
      channels[c]->back() += sign * spec.outlier_size * spec.noise.sigma[c];
    }
    log.T_L.push_back(row.control.T_L);
    log.T_R.push_back(row.control.T_R);
  }
  FindSegments(&log, spec.layout.max_gap);
  return log;
}

}  // namespace twbmr
