// A run's metrics and its kept trace as plain doubles: how a Monte-Carlo run
// travels as one row of a batch's results (batch_evaluator.h), which an MPI
// job gathers from other ranks. Decoding an encoding gives the same bits.
#pragma once

#include <vector>

#include "objectives/metrics.h"

namespace twbmr {

// Doubles of an encoded RunMetrics.
constexpr int kMetricsWidth = 2 + kNumSignalMetrics * kNumSignals + kNumRunMetrics;

void EncodeMetrics(const RunMetrics& m, double* out);
RunMetrics DecodeMetrics(const double* in);

// Two float traces of equal length at most max_rows: their length, then each
// row's pair packed into one double's bytes (1 + max_rows doubles).
void EncodeTracePair(const std::vector<float>& a, const std::vector<float>& b, int max_rows, double* out);
void DecodeTracePair(const double* in, std::vector<float>* a, std::vector<float>* b);

}  // namespace twbmr
