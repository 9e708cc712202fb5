// Evaluates a CostSpec for a gain set by simulating its scenarios, stopping a
// run early once its partial cost (a lower bound of the final one) exceeds a
// bound: most of a search's budget goes to gain sets that fall or are far off.
#pragma once

#include <vector>

#include "core/gain_set.h"
#include "core/lanes.h"
#include "objectives/cost.h"

namespace twbmr {

// Candidate `candidate` of a batch of requests in scenario `scenario`.
struct CandidateRun {
  std::size_t candidate;
  std::size_t scenario;
};

// How one run of a candidate ended: its metrics, or pruned, with the
// scenario's cost as far as it ran (a lower bound of its final cost).
struct RunEnd {
  RunMetrics metrics;
  bool pruned = false;
  double partial = 0;
};

class Objective {
 public:
  // scenarios: the spec's scenarios resolved, in spec order; with
  // spec.samples = n > 0, n runs each (ResolveScenarios), scenario by scenario.
  Objective(const PlantParams& nominal, CostSpec spec, std::vector<Scenario> scenarios);

  // bound: prune once the cost is known to exceed it (infinity: never).
  Evaluation Evaluate(const Gains& gains, double bound = std::numeric_limits<double>::infinity()) const;
  // The same with the set's controller options in every scenario (a stage
  // that frees boundary_layer or eps).
  Evaluation Evaluate(const GainSet& set, double bound = std::numeric_limits<double>::infinity()) const;

  // Candidates as lanes (core/lanes.h): each set's evaluation with its
  // bound, sets[i] run with its controller options where apply_options[i].
  // Every evaluation is what Evaluate gives for that set alone.
  std::vector<Evaluation> EvaluateEach(const std::vector<GainSet>& sets, const std::vector<bool>& apply_options,
                                       const std::vector<double>& bounds) const;

  // On the nominal plant (no samples) every run of every candidate is
  // independent: a run stops once its own scenario's partial cost alone is
  // above the candidate's bound, so the evaluation does not depend on which
  // runs share a batch or a worker. The runs of n candidates as lane batches
  // of at most `width` runs, scenario by scenario, the candidates in order:
  std::vector<std::vector<CandidateRun>> CandidateBatches(std::size_t n, int width) const;
  // One such batch, each run's end in batch order.
  std::vector<RunEnd> RunCandidates(const std::vector<CandidateRun>& batch, const std::vector<GainSet>& sets,
                                    const std::vector<bool>& apply_options, const std::vector<double>& bounds) const;
  // A candidate's evaluation from its runs' ends, in scenarios() order.
  Evaluation FromEnds(const std::vector<RunEnd>& ends) const;

  // Over plant samples (spec.samples > 0) an evaluation is its runs, one per
  // resolved scenario, combined: the runs are independent, so a batch
  // evaluator may spread them (batch/cost_batch.h), a vector's lanes at a
  // time (core/lanes.h). The runs [begin, end) of scenarios():
  std::vector<RunMetrics> EvaluateRuns(const GainSet& set, bool apply_options, std::size_t begin,
                                       std::size_t end) const;
  // The runs of scenarios() as lane batches [begin, end), in order.
  std::vector<std::pair<std::size_t, std::size_t>> RunBatches() const;
  // The evaluation of its runs, in scenarios() order: what Evaluate gives.
  Evaluation FromRuns(const std::vector<RunMetrics>& runs) const;
  bool OverSamples() const { return spec_.samples > 0; }

  const CostSpec& spec() const { return spec_; }
  const std::vector<Scenario>& scenarios() const { return scenarios_; }

 private:
  double Combine(double total, double part, std::size_t i) const;

  PlantParams nominal_;
  CostSpec spec_;
  std::vector<Scenario> scenarios_;
};

}  // namespace twbmr
