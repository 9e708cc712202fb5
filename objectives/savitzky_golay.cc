#include "objectives/savitzky_golay.h"

#include <cmath>

#include <Eigen/Dense>

namespace twbmr {

SavitzkyGolay::SavitzkyGolay(int window, int order) : half_(window / 2) {
  // Least-squares fit of a polynomial in the sample offset i = -h..h: the rows
  // of pinv(A) give the coefficients, and row j is the j-th derivative at 0
  // divided by j!.
  const int n = 2 * half_ + 1;
  Eigen::MatrixXd A(n, order + 1);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j <= order; ++j) A(i, j) = std::pow(static_cast<double>(i - half_), j);
  }
  const Eigen::MatrixXd pinv = (A.transpose() * A).ldlt().solve(A.transpose());
  smooth_.resize(n);
  derivative_.resize(n);
  for (int i = 0; i < n; ++i) {
    smooth_[i] = pinv(0, i);
    derivative_[i] = pinv(1, i);
  }
  // Summation by parts: sum_i d_i x[k+i] = sum_j (x[j+1] - x[j]) sum_{i > j-k} d_i.
  interval_.assign(n - 1, 0.0);
  for (int j = 0; j < n - 1; ++j) {
    for (int i = j + 1; i < n; ++i) interval_[j] += derivative_[i];
  }
}

double SavitzkyGolay::Smooth(const std::vector<double>& x, int k) const {
  double sum = 0;
  for (int i = 0; i < static_cast<int>(smooth_.size()); ++i) sum += smooth_[i] * x[k - half_ + i];
  return sum;
}

double SavitzkyGolay::Derivative(const std::vector<double>& x, int k, double Ts) const {
  double sum = 0;
  for (int i = 0; i < static_cast<int>(derivative_.size()); ++i) sum += derivative_[i] * x[k - half_ + i];
  return sum / Ts;
}

double SavitzkyGolay::HeldAverage(const std::vector<double>& u, int k) const {
  double sum = 0;
  for (int j = 0; j < static_cast<int>(interval_.size()); ++j) sum += interval_[j] * u[k - half_ + j];
  return sum;
}

double SavitzkyGolay::IntervalAverage(const std::vector<double>& x, int k) const {
  double sum = 0;
  for (int j = 0; j < static_cast<int>(interval_.size()); ++j) {
    sum += interval_[j] * 0.5 * (x[k - half_ + j] + x[k - half_ + j + 1]);
  }
  return sum;
}

double SavitzkyGolay::IntervalAverageGain() const {
  // Sample i gets (interval[i-1] + interval[i]) / 2.
  double s = 0;
  const int n = static_cast<int>(interval_.size());
  for (int i = 0; i <= n; ++i) {
    const double w = 0.5 * ((i > 0 ? interval_[i - 1] : 0.0) + (i < n ? interval_[i] : 0.0));
    s += w * w;
  }
  return std::sqrt(s);
}

double SavitzkyGolay::DerivativeGain(double Ts) const {
  double s = 0;
  for (double w : derivative_) s += w * w;
  return std::sqrt(s) / Ts;
}

}  // namespace twbmr
