// Savitzky-Golay smoothing and differentiation: a least-squares polynomial of
// the given order over a centred window of 2h + 1 samples, evaluated (or
// differentiated) at its centre. Chosen over a smoothing spline because it is
// a fixed, linear, symmetric FIR filter: no phase lag, a known noise gain
// (the norm of its weights) for whitening, and the same filter can be applied
// to every signal so that the equations of motion stay consistent.
#pragma once

#include <vector>

namespace twbmr {

class SavitzkyGolay {
 public:
  SavitzkyGolay(int window, int order);

  int half() const { return half_; }
  // Weights over samples k-h .. k+h: smoothed value, and derivative per sample.
  const std::vector<double>& smooth() const { return smooth_; }
  const std::vector<double>& derivative() const { return derivative_; }
  // Weights over the 2h intervals [k-h, k-h+1) .. [k+h-1, k+h) that the
  // derivative filter gives each sample interval's increment (they sum to 1):
  // the average of a held input consistent with the derivative estimate.
  const std::vector<double>& interval() const { return interval_; }

  double Smooth(const std::vector<double>& x, int k) const;
  double Derivative(const std::vector<double>& x, int k, double Ts) const;
  // sum_j interval[j] u[k-h+j]: the held input seen by Derivative at k.
  double HeldAverage(const std::vector<double>& u, int k) const;
  // sum_j interval[j] (x[k-h+j] + x[k-h+j+1]) / 2: a sampled state averaged
  // with the same weights, so that every term of a linear equation is filtered
  // alike (the equation then holds for the filtered signals).
  double IntervalAverage(const std::vector<double>& x, int k) const;
  double IntervalAverageGain() const;

  // Noise gain: std of the derivative for unit white noise on the input.
  double DerivativeGain(double Ts) const;

 private:
  int half_;
  std::vector<double> smooth_, derivative_, interval_;
};

}  // namespace twbmr
