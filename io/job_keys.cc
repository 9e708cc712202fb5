#include "io/job_keys.h"

#include <algorithm>
#include <iterator>

#include <fmt/format.h>

#include "core/controller.h"
#include "core/excitation.h"
#include "core/gains.h"
#include "core/plant_params.h"
#include "core/reference.h"
#include "core/scenario.h"
#include "core/sensors.h"
#include "core/uncertainty.h"
#include "objectives/cost.h"
#include "objectives/identify_spec.h"
#include "objectives/metrics.h"
#include "job/tuning_spec.h"

namespace twbmr {
namespace {

// Defaults are printed from the structs the readers fill, so that the
// reference cannot drift from the code.
std::string Num(double v) { return fmt::format("{}", v); }

const char* kStateUnits[kStateSize] = {"m", "m", "rad", "rad", "m/s", "rad/s", "rad/s"};
const char* kStateMeanings[kStateSize] = {"position x", "position y", "heading beta", "tilt alpha",
                                          "forward speed v", "tilt rate alpha_dot", "yaw rate beta_dot"};

void AddPlant(std::vector<JobKey>* t) {
  const PlantParams p;
  const char* units[kNumPlantParams] = {"m", "m", "m", "kg", "kg", "kg m^2", "kg m^2", "kg m^2", "kg m^2", "kg m^2", "m/s^2", "N m s/rad"};
  const char* meanings[kNumPlantParams] = {
      "distance between the two wheels", "axle to the body's centre of mass", "wheel radius",
      "body (pendulum) mass, wheels excluded", "mass of one wheel", "wheel inertia about its axle",
      "wheel inertia about a diameter", "body inertia about b1 (roll)", "body inertia about b2 (pitch)",
      "body inertia about b3 (yaw)", "gravity", "viscous coefficient of the wheel-body bearing"};
  for (int i = 0; i < kNumPlantParams; ++i) {
    t->push_back({"plant", kPlantParamNames[i], "number", units[i], Num(PlantParamAt(p, i)), meanings[i]});
  }
}

void AddController(std::vector<JobKey>* t) {
  const ControllerOptions c;
  t->insert(t->end(), {
      {"controller", "type", "ftsmc | hsmc", "", "ftsmc", "the fast terminal SMC of the paper, or the conventional hierarchical SMC it is compared with"},
      {"controller", "Ts", "number", "s", Num(c.Ts), "sample period of the controller"},
      {"controller", "substeps", "integer", "", Num(c.substeps), "RK4 steps of the plant per sample"},
      {"controller", "q1", "odd integer", "", Num(c.q1), "numerator of the terminal exponent q1/p1 of S_x (q1 < p1)"},
      {"controller", "p1", "odd integer", "", Num(c.p1), "denominator of the terminal exponent of S_x"},
      {"controller", "q2", "odd integer", "", Num(c.q2), "numerator of the terminal exponent q2/p2 of S_alpha (q2 < p2)"},
      {"controller", "p2", "odd integer", "", Num(c.p2), "denominator of the terminal exponent of S_alpha"},
      {"controller", "eps", "number > 0", "", Num(c.eps), "guard of the fractional power against the singularity at e = 0"},
      {"controller", "boundary_layer", "number >= 0", "", Num(c.boundary_layer), "0 keeps sgn(S); phi > 0 uses sat(S / phi)"},
      {"controller", "torque_limit", "number > 0 or null", "N m", "null", "per-wheel torque clamp; null: none"},
      {"controller", "lowpass", "mapping", "", "{}", "the measurement filter: a first-order low-pass cutoff per channel"},
  });
  for (int i = 0; i < kStateSize; ++i) {
    t->push_back({"controller.lowpass", kStateNames[i], "number > 0, below 1/(2 Ts)", "Hz", "unfiltered",
                  std::string("cutoff of the filter on the measured ") + kStateMeanings[i]});
  }
}

void AddActuator(std::vector<JobKey>* t) {
  const FrictionModel f;
  t->insert(t->end(), {
      {"actuator", "time_constant", "number >= 0", "s", Num(ActuatorModel{}.time_constant),
       "first-order lag of the torque the wheels receive behind the commanded one; 0: ideal"},
      {"actuator", "motor", "mapping", "", "none", "a DC motor on a battery at each wheel: its torque falls with its speed"},
      {"actuator", "friction", "mapping", "", "none", "Coulomb friction of each gearbox"},
      {"actuator.motor", "stall_torque", "number > 0", "N m", "required", "torque at the wheel at zero speed and the battery's full voltage"},
      {"actuator.motor", "no_load_speed", "number > 0", "rad/s", "required", "speed of the wheel relative to the body with no load at full voltage"},
      {"actuator.motor", "drive", "current | voltage", "", "current", "a current loop that compensates the back-EMF while the voltage lasts, or a duty proportional to the torque"},
      {"actuator.friction", "coulomb", "number >= 0", "N m", "required", "Coulomb friction torque per wheel"},
      {"actuator.friction", "smoothing", "number > 0", "rad/s", Num(f.smoothing), "speed of the tanh that smooths the friction's sign"},
  });
}

void AddGains(std::vector<JobKey>* t) {
  const char* units[kNumGains] = {"1/s", "1/s", "1/s", "", "1/s", "", "1/s", "", "1/s", "", "1/s", "", ""};
  const char* meanings[kNumGains] = {
      "backstepping gain on e_x (eq. 40)", "backstepping gain on the heading error (eq. 40)",
      "linear term of S_x (eq. 45)", "terminal term of S_x (eq. 45)", "linear term of S_alpha (eq. 45)",
      "terminal term of S_alpha (eq. 45)", "slope of S_beta (eq. 52)", "switching gain on S (eq. 47)",
      "proportional reaching gain on S (eq. 47)", "switching gain on S_beta (eq. 56)",
      "proportional reaching gain on S_beta (eq. 56)", "weight of S_x in S = zeta S_alpha + gamma S_x (eq. 46)",
      "weight of S_alpha in S (eq. 46)"};
  for (int i = 0; i < kNumGains; ++i) {
    t->push_back({"gains", kGainNames[i], "number >= 0", units[i], "required (all 13, or --gains FILE)", meanings[i]});
  }
}

void AddChannels(std::vector<JobKey>* t, const std::string& place, const std::string& what, const double* defaults) {
  for (int i = 0; i < kStateSize; ++i) {
    t->push_back({place, kStateNames[i], "number", kStateUnits[i], defaults ? Num(defaults[i]) : "0",
                  what + " of " + kStateMeanings[i]});
  }
}

void AddSensors(std::vector<JobKey>* t) {
  const SensorModel s;
  t->insert(t->end(), {
      {"sensors", "noise", "mapping", "", "{}", "standard deviation of the white noise on each measured channel"},
      {"sensors", "bias", "mapping", "", "{}", "constant offset of each measured channel"},
      {"sensors", "delay", "integer >= 0", "samples", Num(s.delay), "the controller sees the measurement of this many samples ago"},
      {"sensors", "seed", "whole number", "", Num(static_cast<double>(s.seed)), "seed of the noise stream"},
      {"sensors", "encoder", "mapping", "", "none", "wheel encoders: v and beta_dot from their counts instead of their own sensors"},
      {"sensors.encoder", "counts_per_rev", "integer > 0", "counts", "required", "counts per wheel revolution relative to the body"},
  });
  AddChannels(t, "sensors.noise", "noise standard deviation", nullptr);
  AddChannels(t, "sensors.bias", "bias", nullptr);
}

void AddScenarios(std::vector<JobKey>* t) {
  const Reference ref;
  const Multisine m;
  t->insert(t->end(), {
      {"scenarios[]", "name", "text", "", "required", "how tuning stages, reports and --scenario name it; unique"},
      {"scenarios[]", "duration", "number", "s", Num(Scenario{}.duration), "length of the run (at most 10^6 samples and 10^8 RK4 steps)"},
      {"scenarios[]", "initial", "mapping", "", "all 0", "initial state"},
      {"scenarios[]", "reference", "mapping", "", "hold at the origin", "what the robot tracks"},
      {"scenarios[]", "disturbance", "mapping", "", "none", "sinusoidal torque added to u1 or u2"},
      {"scenarios[]", "excitation", "mapping", "", "none", "multisine torques added after the controller (identification experiments)"},
      {"scenarios[]", "controller", "mapping", "", "the job's", "overrides of the job's controller: keys as in controller"},
      {"scenarios[]", "plant", "mapping", "", "the job's", "the true plant of this run, overrides of the nominal one: keys as in plant"},
      {"scenarios[]", "sensors", "mapping", "", "the job's", "this run's sensors: keys as in sensors"},
      {"scenarios[]", "actuator", "mapping", "", "the job's", "this run's motor lag, motor and friction: keys as in actuator"},
  });
  AddChannels(t, "scenarios[].initial", "initial value", nullptr);
  t->insert(t->end(), {
      {"scenarios[].reference", "type", "hold | line | circle", "", "hold", "a fixed pose, a straight line or a circle at constant speed"},
      {"scenarios[].reference", "x", "number", "m", Num(ref.x0), "hold: x of the pose"},
      {"scenarios[].reference", "y", "number", "m", Num(ref.y0), "hold: y of the pose"},
      {"scenarios[].reference", "beta", "number", "rad", Num(ref.heading), "hold: heading of the pose"},
      {"scenarios[].reference", "v", "number", "m/s", Num(ref.v), "line, circle: speed along the path"},
      {"scenarios[].reference", "heading", "number", "rad", Num(ref.heading), "line, circle: initial heading of the path"},
      {"scenarios[].reference", "x0", "number", "m", Num(ref.x0), "line, circle: x where the path starts"},
      {"scenarios[].reference", "y0", "number", "m", Num(ref.y0), "line, circle: y where the path starts"},
      {"scenarios[].reference", "radius", "number != 0", "m", Num(ref.radius), "circle: radius (negative turns clockwise)"},
      {"scenarios[].disturbance", "channel", "u1 | u2", "", "u1", "the input it is added to (u1 = T_L + T_R, u2 = T_R - T_L)"},
      {"scenarios[].disturbance", "amplitude", "number", "N m", "0", "d(t) = amplitude sin(frequency t + phase)"},
      {"scenarios[].disturbance", "frequency", "number", "rad/s", "0", "angular frequency of d(t)"},
      {"scenarios[].disturbance", "phase", "number", "rad", "0", "phase of d(t)"},
      {"scenarios[].excitation", "<torque>", "mapping", "", "none", "a multisine on u1 or u2"},
      {"scenarios[].excitation.<torque>", "amplitude", "number", "N m", Num(m.amplitude), "root-mean-square size of the multisine"},
      {"scenarios[].excitation.<torque>", "f_min", "number > 0", "Hz", Num(m.f_min), "lowest component"},
      {"scenarios[].excitation.<torque>", "f_max", "number >= f_min", "Hz", Num(m.f_max), "highest component"},
      {"scenarios[].excitation.<torque>", "components", "integer >= 1", "", Num(m.components), "number of Schroeder-phased sines"},
  });
}

void AddCost(std::vector<JobKey>* t) {
  const CostSpec c;
  const Requirement q;
  const Bands b;
  const std::string p = "tuning.stages[].cost";
  t->insert(t->end(), {
      {p, "scenarios", "list of names", "", "required", "the scenarios this cost runs, each once"},
      {p, "weights", "list of numbers", "", "all 1", "one weight per scenario"},
      {p, "terms", "mapping", "", "{}", "weight of each metric in the cost (robustness: refused, it checks requirements only)"},
      {p, "requirements", "mapping", "", "{}", "bounds metric <= max, penalised past them"},
      {p, "combine", "sum | worst", "", "sum", "how the scenarios' costs become one"},
      {p, "failure_penalty", "number > 0", "", Num(c.failure_penalty), "a run that falls costs failure_penalty (2 - t_fell / T)"},
      {p, "bands", "mapping", "", "docs/model.md", "settling bands of the metrics"},
      {p, "samples", "integer", "", "0", "run each scenario on plant samples 0 .. samples-1 of uncertainty: (0: the nominal plant)"},
      {p, "aggregate", "mean | worst | cvar", "", "mean", "how a scenario's sample costs become one"},
      {p, "cvar_alpha", "number in (0, 1]", "", Num(c.cvar_alpha), "cvar: the mean of the worst ceil(cvar_alpha samples)"},
      {p + ".terms", "<metric>", "number", "", "", "the metric's weight"},
      {p + ".requirements", "<metric>", "mapping", "", "", "a bound on the metric"},
      {p + ".requirements.<metric>", "max", "number", "the metric's", "required", "the bound: met when metric <= max"},
      {p + ".requirements.<metric>", "weight", "number >= 0", "", Num(q.weight), "adds weight (metric / max - 1) past the bound"},
      {p + ".requirements.<metric>", "probability", "number in (0, 1]", "", Num(q.probability), "with samples: met when this fraction of the samples meet it"},
      {p + ".requirements.<metric>", "goal", "true | false", "", "false", "true: a target; missing it on the nominal plant does not make tune exit 4"},
      {p + ".requirements.<metric>", "hard", "true | false", "", "false", "true: a constraint (Deb's rules): any set that meets it ranks before any that misses it, and among those that miss, the smaller miss first; not with goal"},
      {p + ".bands", "position", "number > 0", "m", Num(b.position), "band of e_x and e_y"},
      {p + ".bands", "speed", "number > 0", "m/s", Num(b.speed), "band of v - V_d"},
      {p + ".bands", "angle", "number > 0", "rad", Num(b.angle), "band of alpha and e_beta"},
  });
}

void AddTuning(std::vector<JobKey>* t) {
  const TuningSpec ts;
  const StageSpec s;
  const OptimizerSpec o;
  const GainBound g;
  t->insert(t->end(), {
      {"tuning", "seed", "integer >= 0", "", Num(static_cast<double>(ts.seed)), "seed of every random choice (--seed overrides)"},
      {"tuning", "stages", "list", "", "required", "stages run in order, each from the best of the one before"},
      {"tuning.stages[]", "name", "text", "", "required", "the stage's name (sweep --stage), unique"},
      {"tuning.stages[]", "free", "mapping", "", "required", "the gains this stage searches, with their bounds"},
      {"tuning.stages[]", "hold", "mapping", "", "{}", "gains this stage sets to a value before it searches, and keeps there (not free)"},
      {"tuning.stages[].hold", "<gain>", "number >= 0", "the gain's", "", "the value"},
      {"tuning.stages[]", "cost", "mapping", "", "required", "what this stage minimises"},
      {"tuning.stages[]", "optimizers", "list", "", "required", "run in sequence, each from the previous best (a global method, then a local polish)"},
      {"tuning.stages[]", "starts", "integer >= 1", "", Num(s.starts), "independent multistarts: start 0 from the current gains"},
      {"tuning.stages[]", "halving", "true | false", "", s.halving ? "true" : "false", "successive halving: the better half of the starts continue, round by round, with the last optimizer"},
      {"tuning.stages[]", "fork_spread", "number in [0, 1]", "", Num(s.fork_spread), "with halving, > 0: every round keeps all starts, the survivors continued by forks drawn in a box of this fraction of each range around their best"},
      {"tuning.stages[]", "start_spread", "number in (0, 1]", "", Num(s.start_spread), "starts 1.. (or, with screen, the screened points) are drawn in a box of this fraction of each range around the current gains"},
      {"tuning.stages[]", "screen", "integer", "", Num(s.screen), "points of a quasi-random design evaluated first; its best become the starts (0: none)"},
      {"tuning.stages[].free", "<gain>", "mapping", "", "", "a gain (or eps, boundary_layer, lowpass.<channel> in Hz) this stage searches"},
      {"tuning.stages[].free.<gain>", "lower", "number", "the gain's", "required", "lower bound"},
      {"tuning.stages[].free.<gain>", "upper", "number > lower", "the gain's", "required", "upper bound"},
      {"tuning.stages[].free.<gain>", "scale", "linear | log", "", g.log_scale ? "log" : "linear", "how the search sees the range (log needs lower > 0)"},
      {"tuning.stages[].optimizers[]", "algorithm", "text", "", "required", "an NLopt name (GN_CRS2_LM, LN_SBPLX, ...) or a pagmo one (cmaes, xnes, sade, de1220, pso_gen)"},
      {"tuning.stages[].optimizers[]", "max_evals", "integer >= 1", "", Num(o.max_evals), "evaluations per start"},
      {"tuning.stages[].optimizers[]", "max_time", "number >= 0", "s", Num(o.max_time), "time per start (0: no limit)"},
      {"tuning.stages[].optimizers[]", "xtol_rel", "number >= 0", "", Num(o.xtol_rel), "local algorithms: relative step tolerance"},
      {"tuning.stages[].optimizers[]", "population", "integer >= 1", "", "the method's", "pagmo methods: individuals per generation"},
      {"tuning.stages[].optimizers[]", "sigma", "number in (0, 1]", "", Num(o.sigma), "cmaes, xnes: initial step, a fraction of each range"},
      {"tuning.stages[].optimizers[]", "initial_step", "number in (0, 1]", "", "NLopt's", "NLopt's local methods: first step, a fraction of each range"},
  });
}

void AddUncertainty(std::vector<JobKey>* t) {
  const Uncertainty u;
  t->insert(t->end(), {
      {"uncertainty", "samples", "integer >= 1", "", Num(u.samples), "plant samples drawn (robust costs use the first ones)"},
      {"uncertainty", "seed", "whole number", "", Num(static_cast<double>(u.seed)), "seed of the draws (robustness draws its own stream of it)"},
      {"uncertainty", "identified", "mapping", "", "none", "draw from an identification result (twbmr identify's)"},
      {"uncertainty", "parameters", "mapping", "", "none", "independent distributions of plant parameters"},
      {"uncertainty.identified", "file", "text", "", "required", "the result file, relative to the job"},
      {"uncertainty.identified", "scale", "number > 0", "", "1", "factor on its standard deviations"},
      {"uncertainty.parameters", "<parameter>", "mapping", "", "", "one of normal, uniform, relative"},
      {"uncertainty.parameters.<parameter>", "normal", "mapping", "", "", "{mean, std}"},
      {"uncertainty.parameters.<parameter>", "uniform", "mapping", "", "", "{lower, upper}"},
      {"uncertainty.parameters.<parameter>", "relative", "mapping", "", "", "{std}: normal around the nominal value, std a fraction of it"},
      {"uncertainty.parameters.<parameter>.normal", "mean", "number", "the parameter's", "required", "mean"},
      {"uncertainty.parameters.<parameter>.normal", "std", "number > 0", "the parameter's", "required", "standard deviation"},
      {"uncertainty.parameters.<parameter>.uniform", "lower", "number", "the parameter's", "required", "lower end"},
      {"uncertainty.parameters.<parameter>.uniform", "upper", "number > lower", "the parameter's", "required", "upper end"},
      {"uncertainty.parameters.<parameter>.relative", "std", "number > 0", "", "required", "standard deviation as a fraction of the nominal value"},
      {"uncertainty", "drift", "mapping", "", "none", "what a log cannot know: offsets from each scenario's own (or the identified) value, per sample"},
      {"uncertainty.drift", "<bias>", "mapping", "rad, m/s, rad/s", "none", "sensors.bias.<alpha|v|alpha_dot|beta_dot>: one of normal, uniform, added to the bias"},
      {"uncertainty.drift.<bias>", "normal", "mapping", "", "", "{mean, std}"},
      {"uncertainty.drift.<bias>", "uniform", "mapping", "", "", "{lower, upper}"},
      {"uncertainty.drift.<bias>.normal", "mean", "number", "the bias's", "required", "mean offset"},
      {"uncertainty.drift.<bias>.normal", "std", "number > 0", "the bias's", "required", "standard deviation"},
      {"uncertainty.drift.<bias>.uniform", "lower", "number", "the bias's", "required", "lower end of the offset"},
      {"uncertainty.drift.<bias>.uniform", "upper", "number > lower", "the bias's", "required", "upper end of the offset"},
      {"uncertainty.drift", "sensors.delay", "mapping", "", "none", "whole-sample offsets of the sensors' delay, added (never below 0)"},
      {"uncertainty.drift.sensors.delay", "offsets", "list of whole numbers", "samples", "required", "the offsets, at most 1000 either way"},
      {"uncertainty.drift.sensors.delay", "probabilities", "list of numbers > 0", "", "required", "one per offset, summing to 1"},
      {"uncertainty.drift", "actuator.time_constant", "mapping", "", "none", "{relative: {std}}: the motor's lag times 1 + std z"},
      {"uncertainty.drift.actuator.time_constant", "relative", "mapping", "", "required", "{std}"},
      {"uncertainty.drift.actuator.time_constant.relative", "std", "number > 0", "", "required", "standard deviation of the factor (drawn again until positive)"},
      {"uncertainty.drift", "actuator.motor.stall_torque", "mapping", "", "none", "{relative: {std}}: a batch of motors: the stall torque times 1 + std z"},
      {"uncertainty.drift.actuator.motor.stall_torque", "relative", "mapping", "", "required", "{std}"},
      {"uncertainty.drift.actuator.motor.stall_torque.relative", "std", "number > 0", "", "required", "standard deviation of the factor (drawn again until positive)"},
      {"uncertainty.drift", "actuator.motor.no_load_speed", "mapping", "", "none", "{relative: {std}}: the no-load speed times 1 + std z"},
      {"uncertainty.drift.actuator.motor.no_load_speed", "relative", "mapping", "", "required", "{std}"},
      {"uncertainty.drift.actuator.motor.no_load_speed.relative", "std", "number > 0", "", "required", "standard deviation of the factor (drawn again until positive)"},
      {"uncertainty.drift", "actuator.friction.coulomb", "mapping", "", "none", "{uniform: {lower, upper}}: the gearbox friction (N m per wheel) drawn in place of the scenario's"},
      {"uncertainty.drift.actuator.friction.coulomb", "uniform", "mapping", "", "required", "{lower, upper}"},
      {"uncertainty.drift.actuator.friction.coulomb.uniform", "lower", "number >= 0", "N m", "required", "lowest friction drawn"},
      {"uncertainty.drift.actuator.friction.coulomb.uniform", "upper", "number >= lower", "N m", "required", "highest friction drawn"},
  });
}

void AddIdentify(std::vector<JobKey>* t) {
  const IdentifySpec s;
  const LogSpec l;
  t->insert(t->end(), {
      {"identify", "log", "text", "", "--log FILE", "the logged CSV, relative to the job"},
      {"identify", "columns", "mapping", "", "twbmr's own names", "the log's column for each signal, and its scale to SI units"},
      {"identify", "max_gap", "number >= 1.5", "median periods", Num(s.layout.max_gap), "a longer sample period splits the log into segments"},
      {"identify", "latency", "mapping", "", "none", "profile the readings' latency in whole samples"},
      {"identify", "method", "equation_error | multiple_shooting", "", "equation_error", "residuals of the equations of motion, or of simulated segments"},
      {"identify", "free", "mapping", "", "required", "the parameters to identify, with bounds"},
      {"identify", "consider", "mapping", "", "none", "plant parameters held fixed whose uncertainty the estimates' stds carry (a CAD inertia, say)"},
      {"identify.consider", "<parameter>", "mapping", "", "", "{std: S} in the parameter's unit, or {relative: {std: S}} of the plant's value"},
      {"identify.consider.<parameter>", "std", "number > 0", "the parameter's", "required (or relative)", "standard deviation of the value the fit holds"},
      {"identify.consider.<parameter>", "relative", "mapping", "", "", "{std}: the standard deviation as a fraction of the plant's value"},
      {"identify.consider.<parameter>.relative", "std", "number > 0", "", "required", "the fraction"},
      {"identify", "noise", "mapping", "", "docs/model.md", "standard deviation of each logged channel (weights the residuals)"},
      {"identify", "loss", "mapping", "", "none", "robust loss of the residuals"},
      {"identify", "window", "odd integer >= 5", "samples", Num(s.window), "equation error: Savitzky-Golay window"},
      {"identify", "order", "integer >= 2", "", Num(s.order), "equation error: Savitzky-Golay polynomial order (< window - 1)"},
      {"identify", "segment", "number > 0", "s", Num(s.segment), "multiple shooting: segment length"},
      {"identify", "max_iterations", "integer >= 1", "", Num(s.max_iterations), "Ceres iterations"},
      {"identify.free", "<estimate>", "mapping", "", "", "m_p c I_A I_B I_C J K L m_w, sensors.bias.<alpha|v|alpha_dot|beta_dot>, actuator.time_constant, actuator.motor.stall_torque, actuator.motor.no_load_speed, actuator.friction.coulomb (the last three with multiple_shooting)"},
      {"identify.free.<estimate>", "initial", "number", "the parameter's", "the job's value (the lag: upper / 10)", "where the solver starts (within the bounds; a lag at 0 starts at upper / 10)"},
      {"identify.free.<estimate>", "lower", "number", "the parameter's", "required", "lower bound (>= 0 but for a bias)"},
      {"identify.free.<estimate>", "upper", "number > lower", "the parameter's", "required", "upper bound"},
      {"identify.latency", "max", "integer 0 to 100", "samples", "required", "the largest latency tried; each of 0 .. max is fitted"},
      {"identify.loss", "type", "none | huber | cauchy", "", "none", "the loss"},
      {"identify.loss", "scale", "number > 0", "noise std", Num(s.loss_scale), "where the loss bends"},
  });
  AddChannels(t, "identify.noise", "noise standard deviation", s.noise.sigma);
  t->push_back({"identify.columns", "<signal>", "text or mapping", "", "t v alpha alpha_dot beta_dot T_L T_R required",
                "the column of a signal (t x y beta alpha v alpha_dot beta_dot T_L T_R): a name, or {column, scale, offset}"});
  t->insert(t->end(), {
      {"identify.columns.<signal>", "column", "text", "", "required", "the column's name in the log's header"},
      {"identify.columns.<signal>", "scale", "finite number, not 0", "", "1", "SI value = scale x logged number + offset"},
      {"identify.columns.<signal>", "offset", "finite number", "SI", "0", "added after the scale"},
  });
  t->insert(t->end(), {
      {"log", "scenario", "text", "", "the first", "twbmr log: the scenario whose run is logged"},
      {"log", "seed", "integer >= 0", "", Num(static_cast<double>(l.seed)), "seed of the noise and outliers, and (a stream apart) of the clock's jitter"},
      {"log", "noise", "mapping", "", "docs/model.md", "noise of logging sensors (a scenario without sensors only; with, the log holds their readings)"},
      {"log", "jitter", "number in [0, Ts/2)", "s", Num(l.jitter), "each sample time within +- this of k Ts"},
      {"log", "outliers", "mapping", "", "none", "spikes added to the log"},
      {"log.outliers", "fraction", "number in [0, 1]", "", Num(l.outlier_fraction), "fraction of samples with one channel spiked"},
      {"log.outliers", "size", "number > 0", "noise std", Num(l.outlier_size), "spike size"},
  });
  AddChannels(t, "log.noise", "noise standard deviation", l.noise.sigma);
}

std::vector<JobKey> BuildTable() {
  std::vector<JobKey> t = {
      {"", "plant", "mapping", "", "the paper's robot", "the nominal plant: the controller's model and every scenario's default"},
      {"", "controller", "mapping", "", "docs/model.md", "the sampled controller"},
      {"", "gains", "mapping", "", "--gains FILE", "the 13 gains (tune starts from them)"},
      {"", "sensors", "mapping", "", "ideal", "the sensors of every scenario without its own"},
      {"", "actuator", "mapping", "", "ideal", "the motor lag, motor and friction of every scenario without its own"},
      {"", "scenarios", "list", "", "required (but for identify)", "the runs"},
      {"", "tuning", "mapping", "", "none", "what twbmr tune searches"},
      {"", "robustness", "mapping", "", "none", "what twbmr robustness checks: the keys of a stage's cost, without terms"},
      {"", "uncertainty", "mapping", "", "none", "the uncertain plants (robust costs, robustness)"},
      {"", "identify", "mapping", "", "none", "what twbmr identify estimates"},
      {"", "log", "mapping", "", "none", "how twbmr log makes a synthetic log"},
  };
  AddPlant(&t);
  AddController(&t);
  AddGains(&t);
  AddSensors(&t);
  AddActuator(&t);
  AddScenarios(&t);
  AddTuning(&t);
  AddCost(&t);
  AddUncertainty(&t);
  AddIdentify(&t);
  return t;
}

}  // namespace

const std::vector<JobKey>& JobKeys() {
  static const std::vector<JobKey> table = BuildTable();
  return table;
}

const std::vector<PlaceAlias>& PlaceAliases() {
  static const std::vector<PlaceAlias> aliases = {
      {"scenarios[].controller", "controller"},
      {"scenarios[].plant", "plant"},
      {"scenarios[].sensors", "sensors"},
      {"scenarios[].actuator", "actuator"},
      {"scenarios[].controller.lowpass", "controller.lowpass"},
      {"scenarios[].actuator.motor", "actuator.motor"},
      {"scenarios[].actuator.friction", "actuator.friction"},
      {"scenarios[].sensors.encoder", "sensors.encoder"},
      {"robustness", "tuning.stages[].cost"},
  };
  return aliases;
}

std::vector<std::string> PlaceholderNames(const std::string& placeholder) {
  std::vector<std::string> names;
  if (placeholder == "<gain>") {
    names.assign(std::begin(kGainNames), std::end(kGainNames));
    names.insert(names.end(), {"eps", "boundary_layer"});
    for (const char* channel : kStateNames) names.push_back(std::string("lowpass.") + channel);
  } else if (placeholder == "<parameter>") {
    names.assign(std::begin(kPlantParamNames), std::end(kPlantParamNames));
  } else if (placeholder == "<bias>") {
    for (int i = kBiasAlpha; i < kActuatorTau; ++i) names.push_back(RobotParamName(i));
  } else if (placeholder == "<estimate>") {
    for (int i = 0; i < kNumRobotParams; ++i) names.push_back(RobotParamName(i));
  } else if (placeholder == "<signal>") {
    names.assign(std::begin(kLogSignalNames), std::end(kLogSignalNames));
  } else if (placeholder == "<metric>") {
    names = MetricNames();
  } else if (placeholder == "<torque>") {
    names = {"u1", "u2"};
  }
  return names;
}

namespace {

bool Documents(const std::string& place, const std::string& key) {
  const auto& t = JobKeys();
  return std::any_of(t.begin(), t.end(), [&](const JobKey& k) { return k.place == place && k.key == key; });
}

// The placeholder documented at place that stands for name, or empty.
std::string PlaceholderFor(const std::string& place, const std::string& name) {
  for (const JobKey& k : JobKeys()) {
    if (k.place != place || k.key.empty() || k.key[0] != '<') continue;
    const std::vector<std::string> names = PlaceholderNames(k.key);
    if (std::find(names.begin(), names.end(), name) != names.end()) return k.key;
  }
  return "";
}

}  // namespace

std::string DocumentedPlace(const std::string& place) {
  std::string out;
  std::size_t from = 0;
  while (!place.empty()) {
    std::size_t dot = place.find('.', from);
    // A named key may hold dots itself (a stage frees lowpass.alpha_dot,
    // identification sensors.bias.alpha).
    for (std::size_t next = dot; next != std::string::npos;) {
      next = place.find('.', next + 1);
      const std::string dotted = place.substr(from, next == std::string::npos ? std::string::npos : next - from);
      if (!PlaceholderFor(out, dotted).empty()) dot = next;
    }
    const std::string segment = place.substr(from, dot == std::string::npos ? std::string::npos : dot - from);
    const bool list = segment.size() > 2 && segment.compare(segment.size() - 2, 2, "[]") == 0;
    const std::string key = list ? segment.substr(0, segment.size() - 2) : segment;
    const std::string named = Documents(out, key) ? key : PlaceholderFor(out, key);
    out = (out.empty() ? "" : out + ".") + (named.empty() ? key : named) + (list ? "[]" : "");
    for (const PlaceAlias& a : PlaceAliases()) {
      if (a.place == out) out = a.same_as;
    }
    if (dot == std::string::npos) break;
    from = dot + 1;
  }
  return out;
}

const JobKey* FindJobKey(const std::string& place, const std::string& key) {
  const std::string documented = DocumentedPlace(place);
  std::string name = Documents(documented, key) ? key : PlaceholderFor(documented, key);
  for (const JobKey& k : JobKeys()) {
    if (k.place == documented && k.key == name) return &k;
  }
  return nullptr;
}

namespace {

// A table cell: "hold | line" would end the cell at its bar.
std::string Cell(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace

std::string FormatJobReference() {
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o, "# The job file\n\n"
                    "Every key twbmr reads from a job, place by place. This file is generated from the table the "
                    "readers check their keys against (`twbmr template --reference`; a test keeps the two equal). "
                    "A key absent from the file takes its default. A scenario's `controller:`, `plant:` and "
                    "`sensors:` take the keys of the job's own, and override them for that run. `robustness:` "
                    "takes the keys of a stage's `cost:` but `terms`. Names in angle brackets stand for any "
                    "name of their kind: `<gain>` for kx ... zeta (and eps, boundary_layer, lowpass.x ... lowpass.beta_dot), `<parameter>` for "
                    "a plant parameter, `<bias>` for sensors.bias.alpha, .v, .alpha_dot or .beta_dot, `<estimate>` for what identification may free, `<signal>` for a log's "
                    "signal (t, x, y, beta, alpha, v, alpha_dot, beta_dot, T_L, T_R), `<metric>` for a metric of `twbmr simulate`'s table, `<torque>` for u1 "
                    "or u2.\n");
  std::string place = "-";
  for (const JobKey& k : JobKeys()) {
    if (k.place != place) {
      place = k.place;
      fmt::format_to(o, "\n## {}\n\n| key | type | unit | default | meaning |\n|---|---|---|---|---|\n",
                     place.empty() ? "the top level" : "`" + place + ":`");
    }
    fmt::format_to(o, "| `{}` | {} | {} | {} | {} |\n", k.key, Cell(k.type), Cell(k.unit), Cell(k.fallback), Cell(k.meaning));
  }
  return fmt::to_string(out);
}

}  // namespace twbmr
