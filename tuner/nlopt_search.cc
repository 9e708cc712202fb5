#include "tuner/nlopt_search.h"

#include <algorithm>
#include <exception>

#include <fmt/format.h>
#include <nlopt.hpp>

#include "base/input_error.h"

#include "base/interrupt.h"

namespace twbmr {
namespace {

struct CallbackContext {
  const Objective* objective;
  const SearchSpace* space;
  StartResult* result;
  int stage, start;
  const std::function<void(double)>* on_evaluation;
  const std::vector<HistoryRow>* replay;
  std::exception_ptr error;
};

// The recorded row for the next evaluation, if the checkpoint has it for this
// very point.
const HistoryRow* Replayed(const CallbackContext& ctx, unsigned n, const double* z) {
  const std::size_t next = ctx.result->history.size();
  if (!ctx.replay || next >= ctx.replay->size()) return nullptr;
  const HistoryRow& row = (*ctx.replay)[next];
  if (row.z.size() != n || !std::equal(row.z.begin(), row.z.end(), z)) return nullptr;
  return &row;
}

double NloptObjective(unsigned n, const double* z, double* /*grad: derivative-free only*/, void* data) {
  auto* ctx = static_cast<CallbackContext*>(data);
  try {
    if (Interrupted()) {
      ctx->result->interrupted = true;
      throw nlopt::forced_stop();
    }
    StartResult& r = *ctx->result;
    double cost = 0;
    std::string outcome;
    if (const HistoryRow* row = Replayed(*ctx, n, z)) {
      cost = row->cost;
      outcome = row->outcome;
      ++r.replayed;
    } else {
      // Prune against this start's own best: the answer then does not depend
      // on how starts are spread over threads.
      const GainSet set = ctx->space->ToGainSet(z);
      const Evaluation ev = ctx->space->AppliesOptions() ? ctx->objective->Evaluate(set, r.best_cost)
                                                         : ctx->objective->Evaluate(set.gains, r.best_cost);
      cost = ev.cost;
      outcome = ev.Describe();
    }
    r.history.push_back({ctx->stage, ctx->start, static_cast<int>(r.history.size()), cost, outcome,
                         std::vector<double>(z, z + n)});
    if (cost < r.best_cost) {
      r.best_cost = cost;
      r.z_best.assign(z, z + n);
      r.best_stays_up = outcome == Evaluation{}.Describe();  // completed every scenario
    }
    (*ctx->on_evaluation)(cost);
    return cost;
  } catch (const nlopt::forced_stop&) {
    throw;
  } catch (...) {
    ctx->error = std::current_exception();
    throw nlopt::forced_stop();
  }
}

}  // namespace

// An nlopt::opt set up for one optimizer of a stage: bounds, budget and tolerance.
nlopt::opt Configure(const OptimizerSpec& spec, const SearchSpace& space) {
  nlopt::opt opt(spec.algorithm.c_str(), static_cast<unsigned>(space.dimension()));
  opt.set_lower_bounds(space.Lower());
  opt.set_upper_bounds(space.Upper());
  opt.set_maxeval(spec.max_evals);
  if (spec.max_time > 0) opt.set_maxtime(spec.max_time);
  if (spec.algorithm[0] == 'L') opt.set_xtol_rel(spec.xtol_rel);
  return opt;
}

double StopAtOnce(unsigned, const double*, double*, void*) { throw nlopt::forced_stop(); }

void CheckOptimizer(const OptimizerSpec& spec, const SearchSpace& space) {
  const auto refuse = [&](const std::string& why) {
    throw InputError(fmt::format("{}: NLopt refuses '{}': {}", spec.where, spec.algorithm, why));
  };
  if (static_cast<int>(nlopt_algorithm_from_string(spec.algorithm.c_str())) < 0) {
    throw InputError(fmt::format("{}: unknown NLopt algorithm '{}' (e.g. GN_CRS2_LM, GN_DIRECT_L, GN_ISRES, LN_SBPLX, "
                                 "LN_BOBYQA, LN_NELDERMEAD)", spec.where, spec.algorithm));
  }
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
  } catch (const std::invalid_argument& e) {
    refuse(e.what());
  } catch (const std::exception& e) {
    refuse(e.what());
  }
}

StartResult RunStart(const Objective& objective, const SearchSpace& space, const std::vector<OptimizerSpec>& optimizers,
                     const std::vector<double>& z0, unsigned long seed, int stage, int start,
                     const std::function<void(double cost)>& on_evaluation, const std::vector<HistoryRow>* replay) {
  StartResult result;
  result.z_best = z0;
  CallbackContext ctx{&objective, &space, &result, stage, start, &on_evaluation, replay, nullptr};
  for (std::size_t i = 0; i < optimizers.size() && !result.interrupted; ++i) {
    const OptimizerSpec& spec = optimizers[i];
    nlopt::opt opt = Configure(spec, space);
    opt.set_min_objective(NloptObjective, &ctx);
    // NLopt's generator is thread-local: seeding it here makes this start
    // reproducible on whichever thread runs it.
    nlopt::srand(seed * 7919 + i);
    std::vector<double> x = result.z_best;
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
    }
    if (ctx.error) std::rethrow_exception(ctx.error);
    result.terminations.push_back(termination);
  }
  return result;
}

}  // namespace twbmr
