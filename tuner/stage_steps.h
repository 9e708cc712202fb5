// The steps of one tuning stage (tuner/tuner.cc runs them in turn): the
// screening design's costs, where the starts begin, and the starts' searches
// served by the cost broker. Internal to tuner/.
#pragma once

#include <functional>
#include <map>
#include <utility>
#include <vector>

#include "tuner/cost_broker.h"
#include "tuner/searcher.h"
#include "tuner/search_space.h"
#include "tuner/tuner.h"

namespace twbmr {

// The replayed rows of each (stage, start), in evaluation order.
using Replay = std::map<std::pair<int, int>, std::vector<HistoryRow>>;
Replay GroupReplay(const std::vector<HistoryRow>& rows);
const std::vector<HistoryRow>* ReplayOf(const Replay& replay, int stage, int start);

// Screening: the design's points in batches (the run may stop between two),
// replayed where the checkpoint has them. Returns the design's costs so far.
std::vector<double> Screen(const std::vector<std::vector<double>>& design, const SearchSpace& space, int stage,
                           const std::vector<HistoryRow>* replay, const CostBroker::EvaluateBatch& evaluate,
                           const std::function<void(const HistoryRow&)>& on_record,
                           const std::function<bool()>& stopped, TuneResult* out);

// Where each start begins: the best screened points, else the current gains
// and points drawn at random (in the box around them with start_spread < 1).
std::vector<std::vector<double>> StartPoints(const StageSpec& stage, const SearchSpace& space, const GainSet& current,
                                             unsigned long seed, int si, const std::vector<std::vector<double>>& design,
                                             const std::vector<double>& screened);

// The starts of a stage, one thread each, their costs served by the broker:
// as ready where as_ready has workers, else in lockstep batches by
// `evaluate` on this thread.
std::vector<StartResult> SearchFrom(const StageSpec& stage, const SearchSpace& space,
                                    const std::vector<std::vector<double>>& z0, unsigned long seed, int si,
                                    const Replay& replay, const CostBroker::EvaluateBatch& evaluate,
                                    const CostBroker::AsReady& as_ready,
                                    const std::function<void(const HistoryRow&)>* on_record,
                                    const std::function<bool()>& stopped);

}  // namespace twbmr
