// Runs in lockstep, one per lane of the processor's widest vector of
// doubles (docs/model.md §14). The runs of a batch share their scenario's
// time line (duration, sample period, reference, disturbance, sensor delay)
// and may differ in everything a plant sample or a candidate changes: the
// true plant, the initial state, the gains and controller options, the
// sensors' noise, bias and seed, the actuator's lag.
//
// A lane executes the same instructions whatever its neighbours hold, so a
// run's rows and metrics are the same bits alone or among others: one run
// (Simulate) is this code with one active lane.
#pragma once

#include <vector>

#include "core/lane_inputs.h"
#include "core/scenario.h"

namespace twbmr {

// Lanes of the widest instruction set this processor runs, and its name.
int MachineLanes();
const char* LaneInstructionSet();

// How many runs a batched evaluation packs per vector: 1 to MachineLanes(),
// the machine's width unless set (tune, robustness, sweep, bench --lanes).
// Results do not depend on it.
int Lanes();
void SetLanes(int lanes);

// One run of a batch.
struct LaneRun {
  const Scenario* scenario;
  const Gains* gains;
};

// Whether runs of these scenarios may share a batch: the same time line.
bool ShareLanes(const Scenario& a, const Scenario& b);

struct LaneBatchOptions {
  const Bands* bands = nullptr;  // accumulate metrics with these bands; none: no metrics
  int row_stride = 0;            // hand every row_stride-th row to the sink
  LaneSink* sink = nullptr;
  ExternalController* external = nullptr;  // the controller of the batch's one run, when not the lanes' own
};

// Runs up to MachineLanes() runs that ShareLanes, with the controller's
// model `nominal`, and gives each its summary (and metric sums).
std::vector<LaneResult> RunBatch(const PlantParams& nominal, const std::vector<LaneRun>& runs,
                                 const LaneBatchOptions& options);

// The runs grouped into batches of at most min(width, Lanes()) that
// ShareLanes, in order:
// each batch is [begin, end) of the runs.
std::vector<std::pair<std::size_t, std::size_t>> LaneBatches(const std::vector<LaneRun>& runs, int width = Lanes());

// The metrics of each run, batch by batch.
std::vector<RunMetrics> EvaluateInLanes(const PlantParams& nominal, const std::vector<LaneRun>& runs,
                                        const Bands& bands);

}  // namespace twbmr
