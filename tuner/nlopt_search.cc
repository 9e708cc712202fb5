#include "tuner/nlopt_search.h"

#include <algorithm>
#include <exception>

#include <nlopt.hpp>

#include "tuner/interrupt.h"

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

double Evaluate(unsigned n, const double* z, double* /*grad: derivative-free only*/, void* data) {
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
      const Evaluation ev = ctx->objective->Evaluate(ctx->space->ToGains(z), r.best_cost);
      cost = ev.cost;
      outcome = ev.Describe();
    }
    r.history.push_back({ctx->stage, ctx->start, static_cast<int>(r.history.size()), cost, outcome,
                         std::vector<double>(z, z + n)});
    if (cost < r.best_cost) {
      r.best_cost = cost;
      r.z_best.assign(z, z + n);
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

StartResult RunStart(const Objective& objective, const SearchSpace& space, const std::vector<OptimizerSpec>& optimizers,
                     const std::vector<double>& z0, unsigned long seed, int stage, int start,
                     const std::function<void(double cost)>& on_evaluation, const std::vector<HistoryRow>* replay) {
  StartResult result;
  result.z_best = z0;
  CallbackContext ctx{&objective, &space, &result, stage, start, &on_evaluation, replay, nullptr};
  const unsigned n = static_cast<unsigned>(space.dimension());
  for (std::size_t i = 0; i < optimizers.size() && !result.interrupted; ++i) {
    const OptimizerSpec& spec = optimizers[i];
    nlopt::opt opt(spec.algorithm.c_str(), n);
    opt.set_lower_bounds(space.Lower());
    opt.set_upper_bounds(space.Upper());
    opt.set_maxeval(spec.max_evals);
    if (spec.max_time > 0) opt.set_maxtime(spec.max_time);
    if (spec.algorithm[0] == 'L') opt.set_xtol_rel(spec.xtol_rel);
    if (spec.algorithm.rfind("GN_MLSL", 0) == 0 || spec.algorithm.rfind("G_MLSL", 0) == 0) {
      nlopt::opt local(nlopt::LN_BOBYQA, n);
      local.set_xtol_rel(1e-4);
      opt.set_local_optimizer(local);
    }
    opt.set_min_objective(Evaluate, &ctx);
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
      termination = std::string("INVALID_ARGS: ") + e.what();
    }
    if (ctx.error) std::rethrow_exception(ctx.error);
    result.terminations.push_back(termination);
  }
  return result;
}

}  // namespace twbmr
