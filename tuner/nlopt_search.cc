#include "tuner/nlopt_search.h"

#include <exception>

#include <fmt/format.h>
#include <nlopt.hpp>

#include "base/input_error.h"

namespace twbmr {
namespace {

struct CallbackContext {
  Searcher* searcher;
  std::exception_ptr error;  // anything but a stop, rethrown after NLopt returns
  bool stopped = false;
  bool budget_spent = false;  // NLopt asked past its maxeval (some algorithms do)
};

double NloptObjective(unsigned n, const double* z, double* /*grad: derivative-free only*/, void* data) {
  auto* ctx = static_cast<CallbackContext*>(data);
  try {
    return ctx->searcher->Cost(std::vector<double>(z, z + n));
  } catch (const SearchStopped&) {
    ctx->stopped = true;
  } catch (const BudgetSpent&) {
    ctx->budget_spent = true;
  } catch (...) {
    ctx->error = std::current_exception();
  }
  throw nlopt::forced_stop();
}

// An nlopt::opt set up for one optimizer of a stage: bounds, budget and tolerance.
nlopt::opt Configure(const OptimizerSpec& spec, const SearchSpace& space) {
  nlopt::opt opt(spec.algorithm.c_str(), static_cast<unsigned>(space.dimension()));
  opt.set_lower_bounds(space.Lower());
  opt.set_upper_bounds(space.Upper());
  opt.set_maxeval(spec.max_evals);
  if (spec.max_time > 0) opt.set_maxtime(spec.max_time);
  if (spec.algorithm[0] == 'L') opt.set_xtol_rel(spec.xtol_rel);
  if (spec.initial_step > 0) {
    const std::vector<double> lower = space.Lower(), upper = space.Upper();
    std::vector<double> step(lower.size());
    for (std::size_t i = 0; i < step.size(); ++i) step[i] = spec.initial_step * (upper[i] - lower[i]);
    opt.set_initial_step(step);
  }
  return opt;
}

double StopAtOnce(unsigned, const double*, double*, void*) { throw nlopt::forced_stop(); }

}  // namespace

bool IsNloptAlgorithm(const std::string& name) {
  return static_cast<int>(nlopt_algorithm_from_string(name.c_str())) >= 0;
}

void CheckNloptOptimizer(const OptimizerSpec& spec, const SearchSpace& space) {
  const auto refuse = [&](const std::string& why) {
    throw InputError(fmt::format("{}: NLopt refuses '{}': {}", spec.where, spec.algorithm, why));
  };
  if (spec.algorithm[1] != 'N') {
    refuse("twbmr needs a derivative-free algorithm (GN_* or LN_*, e.g. GN_CRS2_LM, GN_DIRECT_L, LN_SBPLX, LN_BOBYQA)");
  }
  try {
    nlopt::opt opt = Configure(spec, space);
    // NLopt checks the rest of its arguments (a local optimizer that MLSL
    // needs, bounds an algorithm does not take) only when it starts.
    opt.set_min_objective(StopAtOnce, nullptr);
    std::vector<double> x = space.FromUnit(std::vector<double>(static_cast<std::size_t>(space.dimension()), 0.5));
    double f = 0;
    opt.optimize(x, f);
  } catch (const nlopt::forced_stop&) {
    return;  // it started: NLopt takes this optimizer
  } catch (const std::exception& e) {
    refuse(e.what());
  }
}

std::string RunNlopt(const OptimizerSpec& spec, unsigned long seed, Searcher* searcher) {
  CallbackContext ctx{searcher, nullptr};
  nlopt::opt opt = Configure(spec, searcher->space());
  opt.set_min_objective(NloptObjective, &ctx);
  // NLopt's generator is thread-local: seeding it here makes this run
  // reproducible on whichever thread runs it.
  nlopt::srand(seed);
  std::vector<double> x = searcher->result().z_best;
  double f = 0;
  std::string termination;
  try {
    termination = nlopt_result_to_string(static_cast<nlopt_result>(opt.optimize(x, f)));
  } catch (const nlopt::forced_stop&) {
    termination = "FORCED_STOP";
  } catch (const nlopt::roundoff_limited&) {
    termination = "ROUNDOFF_LIMITED";
  } catch (const std::invalid_argument& e) {
    if (!ctx.error) throw InputError(fmt::format("{}: NLopt refuses '{}': {}", spec.where, spec.algorithm, e.what()));
  } catch (const std::runtime_error& e) {
    // NLopt gave up (e.g. a simplex from a point on a bound): the run so far
    // stands, and the stage goes on.
    termination = fmt::format("FAILURE ({})", e.what());
  }
  if (ctx.error) std::rethrow_exception(ctx.error);
  if (ctx.stopped) throw SearchStopped();
  return ctx.budget_spent ? "MAXEVAL_REACHED" : termination;
}

}  // namespace twbmr
