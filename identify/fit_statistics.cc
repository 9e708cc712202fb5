#include "identify/fit_statistics.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include <Eigen/Dense>
#include <fmt/format.h>
#include <fmt/ranges.h>

namespace twbmr {
namespace {

// A relative eigenvalue of the scaled information matrix below this is a
// direction the equations cannot see at all (round-off level), as opposed to
// one the data merely excites poorly.
constexpr double kStructuralRcond = 1e-12;
// Relative standard deviations above this are reported as poorly determined.
constexpr double kPoorlyDetermined = 0.1;
// Newey-West estimate of cov(sum_k g_k), g_k = J_k' r_k the score of residual
// block k: the smoothing filter correlates neighbouring samples' residuals, so
// the plain J'J underestimates the spread of the estimates.
Eigen::MatrixXd NeweyWestScoreCovariance(const ceres::CRSMatrix& J, const std::vector<double>& r, int rows_per_block, int n_free, int lags) {
  const int blocks = J.num_rows / rows_per_block;
  std::vector<Eigen::VectorXd> g(blocks, Eigen::VectorXd::Zero(n_free));
  for (int row = 0; row < J.num_rows; ++row) {
    for (int i = J.rows[row]; i < J.rows[row + 1]; ++i) {
      if (J.cols[i] < n_free) g[row / rows_per_block][J.cols[i]] += J.values[i] * r[row];
    }
  }
  Eigen::MatrixXd score_covariance = Eigen::MatrixXd::Zero(n_free, n_free);
  for (int lag = 0; lag <= lags; ++lag) {
    Eigen::MatrixXd acc = Eigen::MatrixXd::Zero(n_free, n_free);
    for (int k = lag; k < blocks; ++k) acc += g[k] * g[k - lag].transpose();
    const double w = 1.0 - static_cast<double>(lag) / (lags + 1);
    score_covariance += lag == 0 ? acc : w * (acc + acc.transpose());
  }
  return score_covariance;
}

// "I_A, I_C and K in proportion 1 : 1 : -0.5": a direction in parameter space.
std::string Combination(const IdentifySpec& spec, const Eigen::VectorXd& direction) {
  std::vector<std::string> names, parts;
  for (std::size_t i = 0; i < spec.free.size(); ++i) {
    const double a = direction[static_cast<int>(i)];
    if (std::abs(a) < 1e-3) continue;
    names.push_back(RobotParamName(spec.free[i].param));
    parts.push_back(fmt::format("{:.3g}", a));
  }
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i) {
    list += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  }
  return names.size() == 1 ? list : list + " in proportion " + fmt::format("{}", fmt::join(parts, " : "));
}

// Index of the first entry of d that is not negligible (to normalise by it).
int FirstSignificant(const Eigen::VectorXd& d) {
  const double big = d.cwiseAbs().maxCoeff();
  for (int i = 0; i < d.size(); ++i) {
    if (std::abs(d[i]) > 1e-3 * big) return i;
  }
  return 0;
}

bool AtBound(const FreeParameter& f, double value) {
  return value <= f.lower + 1e-9 * (f.upper - f.lower) || value >= f.upper - 1e-9 * (f.upper - f.lower);
}

// Evaluation over every parameter block and residual block, in the order
// the statistics read them.
ceres::Problem::EvaluateOptions EvaluateAll(const IdentifyProblem* b) {
  ceres::Problem::EvaluateOptions eo;
  eo.parameter_blocks.assign(b->blocks.begin(), b->blocks.end());
  eo.residual_blocks = b->residual_blocks;
  eo.num_threads = 1;
  return eo;
}

// J'J of the whitened residuals at the current point, with J and the
// residuals.
Eigen::MatrixXd GramAtSolution(IdentifyProblem* b, ceres::CRSMatrix* J, std::vector<double>* residuals) {
  double cost = 0;
  b->problem->Evaluate(EvaluateAll(b), &cost, residuals, nullptr, J);
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(J->num_cols, J->num_cols);
  for (int row = 0; row < J->num_rows; ++row) {
    for (int i = J->rows[row]; i < J->rows[row + 1]; ++i) {
      for (int j = J->rows[row]; j < J->rows[row + 1]; ++j) H(J->cols[i], J->cols[j]) += J->values[i] * J->values[j];
    }
  }
  return H;
}

// std_dev, its two parts and the correlation from the two covariances.
void SetStdAndCorrelation(IdentifyResult* res) {
  const Eigen::MatrixXd c = res->noise_covariance + res->consider_covariance;
  const Eigen::Index n = c.rows();
  res->correlation.resize(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    ParameterEstimate& e = res->estimates[static_cast<std::size_t>(i)];
    e.std_dev = std::sqrt(std::max(0.0, c(i, i)));
    e.std_noise = std::sqrt(std::max(0.0, res->noise_covariance(i, i)));
    e.std_consider = std::sqrt(std::max(0.0, res->consider_covariance(i, i)));
    for (Eigen::Index j = 0; j < n; ++j) {
      const double d = std::sqrt(c(i, i) * c(j, j));
      res->correlation(i, j) = d > 0 ? c(i, j) / d : (i == j ? 1.0 : 0.0);
    }
  }
}

}  // namespace

// J'J of the whitened problem over all parameter blocks (tangent space,
// theta's free entries first), reduced onto the free plant parameters by
// eliminating the segment states (a Schur complement).
Information EvaluateInformation(IdentifyProblem* b, const IdentifySpec& spec) {
  const int n_free = static_cast<int>(spec.free.size());
  ceres::CRSMatrix J;
  Information info;
  const Eigen::MatrixXd H = GramAtSolution(b, &J, &info.residuals);
  if (spec.method == IdentifyMethod::kEquationError) {
    info.score_covariance = NeweyWestScoreCovariance(J, info.residuals, static_cast<int>(b->channels.size()), n_free, b->correlation_lags);
  }
  const int n_other = J.num_cols - n_free;
  if (n_other == 0) {
    info.H = H;
    return info;
  }
  const Eigen::MatrixXd Hss = H.bottomRightCorner(n_other, n_other);
  const Eigen::MatrixXd Hst = H.bottomLeftCorner(n_other, n_free);
  info.H = H.topLeftCorner(n_free, n_free) - Hst.transpose() * Hss.ldlt().solve(Hst);
  return info;
}

double CheckIdentifiable(const IdentifySpec& all, const Eigen::MatrixXd& H_all, const double* theta, IdentifyResult* res) {
  IdentifySpec spec = all;
  spec.free.clear();
  std::vector<int> inside;
  for (std::size_t i = 0; i < all.free.size(); ++i) {
    // A lag at its lower bound is a result with a one-sided limit: its
    // derivatives vanish at 0, so it is no direction the fit could see.
    const bool lag_at_bound = theta[kActuatorTau] <= kIdealLag || AtBound(all.free[i], theta[kActuatorTau]);
    if (all.free[i].param == kActuatorTau && lag_at_bound) continue;
    inside.push_back(static_cast<int>(i));
    spec.free.push_back(all.free[i]);
  }
  const int n = static_cast<int>(spec.free.size());
  if (n == 0) return 1;
  Eigen::MatrixXd H(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) H(i, j) = H_all(inside[i], inside[j]);
  }
  Eigen::VectorXd scale(n);
  for (int i = 0; i < n; ++i) {
    const FreeParameter& f = spec.free[i];
    scale[i] = std::max(std::abs(theta[f.param]), 1e-3 * (f.upper - f.lower));
  }
  const Eigen::MatrixXd Hs = scale.asDiagonal() * H * scale.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(Hs);
  const Eigen::VectorXd lambda = eig.eigenvalues();  // ascending
  const double lmax = std::max(lambda[n - 1], 1e-300);
  std::string problems;
  for (int i = 0; i < n; ++i) {
    if (lambda[i] > kStructuralRcond * lmax) break;
    Eigen::VectorXd d = scale.asDiagonal() * eig.eigenvectors().col(i);
    d /= d[FirstSignificant(d)];
    problems += fmt::format("{}changing {} leaves the fit unchanged", problems.empty() ? "" : "; ", Combination(spec, d));
  }
  if (!problems.empty()) {
    throw NotIdentifiable("the free parameters are not identifiable together: " + problems +
                          " (free fewer of them, or fix one of each combination at a measured value)");
  }
  const double condition = std::sqrt(lmax / std::max(lambda[0], 1e-300));
  if (condition > 1e4) {
    Eigen::VectorXd d = scale.asDiagonal() * eig.eigenvectors().col(0);
    d /= d[FirstSignificant(d)];
    res->warnings.push_back(fmt::format("the log excites {} only weakly (condition {:.3g} in relative units): "
                                        "add excitation or fix one of these parameters",
                                        Combination(spec, d), condition));
  }
  return condition;
}

void ComputeCovariance(IdentifyProblem* b, const IdentifySpec& spec, const Information& info, IdentifyResult* res) {
  ceres::Covariance::Options co;
  co.num_threads = 1;
  co.algorithm_type = ceres::SPARSE_QR;
  res->covariance = "sparse_qr";
  std::vector<std::pair<const double*, const double*>> blocks = {{b->block, b->block}};
  auto cov = std::make_unique<ceres::Covariance>(co);
  if (!cov->Compute(blocks, b->problem.get())) {
    // Rank-deficient Jacobian: the SVD gives a pseudo-inverse instead.
    co.algorithm_type = ceres::DENSE_SVD;
    co.null_space_rank = -1;
    res->covariance = "dense_svd";
    cov = std::make_unique<ceres::Covariance>(co);
    if (!cov->Compute(blocks, b->problem.get())) throw NotIdentifiable("the covariance of the estimates cannot be computed");
  }
  double full[kNumRobotParams * kNumRobotParams];
  cov->GetCovarianceBlock(b->block, b->block, full);
  const int n = static_cast<int>(spec.free.size());
  Eigen::MatrixXd c(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) c(i, j) = full[i * b->block_size + j];
  }
  if (info.score_covariance.size() > 0) {
    c = c * info.score_covariance * c;  // sandwich: (J'J)^-1 cov(score) (J'J)^-1
    res->covariance += "+newey_west";
  } else {
    c *= res->std_scale * res->std_scale;
  }
  res->noise_covariance = c;
  res->consider_covariance = Eigen::MatrixXd::Zero(n, n);
  SetStdAndCorrelation(res);
}

Eigen::MatrixXd FixedSensitivity(IdentifyProblem* b, const IdentifySpec& spec, const std::vector<int>& fixed) {
  const int n_free = static_cast<int>(spec.free.size());
  ceres::CRSMatrix J;
  std::vector<double> r;
  const Eigen::MatrixXd H = GramAtSolution(b, &J, &r);
  const ceres::Problem::EvaluateOptions eo = EvaluateAll(b);
  double cost = 0;
  // J'B, column by column: B's column is the residuals' central difference
  // in the fixed parameter, which the residual blocks read from the layout.
  Eigen::MatrixXd JtB = Eigen::MatrixXd::Zero(J.num_cols, static_cast<Eigen::Index>(fixed.size()));
  for (std::size_t c = 0; c < fixed.size(); ++c) {
    double& value = b->layout.fixed[fixed[c]];
    const double saved = value, step = 1e-4 * std::max(std::abs(saved), 1e-6);
    std::vector<double> up, down;
    value = saved + step;
    b->problem->Evaluate(eo, &cost, &up, nullptr, nullptr);
    value = saved - step;
    b->problem->Evaluate(eo, &cost, &down, nullptr, nullptr);
    value = saved;
    for (int row = 0; row < J.num_rows; ++row) {
      const double dr = (up[row] - down[row]) / (2 * step);
      for (int i = J.rows[row]; i < J.rows[row + 1]; ++i) JtB(J.cols[i], static_cast<Eigen::Index>(c)) += J.values[i] * dr;
    }
  }
  const Eigen::MatrixXd S = -H.ldlt().solve(JtB);
  return S.topRows(n_free);
}

void ConsiderFixedParameters(IdentifyProblem* b, const IdentifySpec& spec, IdentifyResult* res) {
  const int n = static_cast<int>(spec.free.size());
  if (!spec.consider.empty()) {
    std::vector<int> fixed;
    Eigen::VectorXd variance(static_cast<Eigen::Index>(spec.consider.size()));
    for (std::size_t c = 0; c < spec.consider.size(); ++c) {
      fixed.push_back(spec.consider[c].param);
      variance[static_cast<Eigen::Index>(c)] = spec.consider[c].std_dev * spec.consider[c].std_dev;
    }
    res->considered = spec.consider;
    res->sensitivity = FixedSensitivity(b, spec, fixed);
    res->consider_covariance = res->sensitivity * variance.asDiagonal() * res->sensitivity.transpose();
    SetStdAndCorrelation(res);
    return;
  }
  // Which value from CAD would the estimates most want measured better? The
  // inertias: masses and lengths are weighed and measured.
  std::vector<int> candidates;
  for (const char* name : {"I_A", "I_B", "I_C", "J", "K"}) {
    const int index = PlantParamIndex(name);
    const bool free = std::any_of(spec.free.begin(), spec.free.end(), [&](const FreeParameter& f) { return f.param == index; });
    if (!free && b->layout.fixed[index] != 0) candidates.push_back(index);
  }
  if (candidates.empty() || n == 0) return;
  const Eigen::MatrixXd S = FixedSensitivity(b, spec, candidates);
  double worst = 0;
  int worst_fixed = -1, worst_free = -1;
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    for (int i = 0; i < n; ++i) {
      const double std_dev = res->estimates[static_cast<std::size_t>(i)].std_dev;
      if (!(std_dev > 0)) continue;
      const double moved = std::abs(S(i, static_cast<Eigen::Index>(c))) * 0.1 * std::abs(b->layout.fixed[candidates[c]]) / std_dev;
      if (moved > worst) {
        worst = moved;
        worst_fixed = candidates[c];
        worst_free = i;
      }
    }
  }
  if (worst_fixed < 0 || worst < 1) return;
  res->warnings.push_back(fmt::format(
      "the estimates depend most on the fixed {}: a 10 % error in it moves {} by {:.3g} of its std; if it is a CAD "
      "value, give identify.consider: {{{}: {{relative: {{std: ...}}}}}} so that the stds carry it",
      kPlantParamNames[worst_fixed], RobotParamName(spec.free[static_cast<std::size_t>(worst_free)].param), worst,
      kPlantParamNames[worst_fixed]));
}

void LimitsAtBounds(IdentifyProblem* b, const IdentifySpec& spec, IdentifyResult* res) {
  // Half the chi-square(1) quantile at 90 %: the one-sided 95 % rise of ceres'
  // cost, in units of the noise the fit found.
  const double rise = 0.5 * 2.705543454095404 * res->std_scale * res->std_scale;
  const auto cost = [&] {
    double c = 0;
    b->problem->Evaluate(ceres::Problem::EvaluateOptions(), &c, nullptr, nullptr, nullptr);
    return c;
  };
  const double at = cost();
  for (int j = 0; j < b->layout.n; ++j) {
    const FreeParameter& f = spec.free[j];
    ParameterEstimate& e = res->estimates[j];
    e.at_bound = AtBound(f, b->block[j]);
    if (!e.at_bound) continue;
    e.at_lower = b->block[j] - f.lower < f.upper - b->block[j];
    const double value = b->block[j], range = f.upper - f.lower, away = e.at_lower ? 1 : -1;
    const auto rise_at = [&](double step) {
      b->block[j] = value + away * step;
      return cost() - at;
    };
    // Double the step from a billionth of the range until the cost has risen
    // enough (or the range ends), then halve the bracket.
    double lo = 0, hi = 1e-9 * range;
    while (hi < range && rise_at(hi) < rise) lo = hi, hi = std::min(range, 2 * hi);
    for (int i = 0; i < 40 && hi - lo > 1e-6 * hi; ++i) {
      const double mid = 0.5 * (lo + hi);
      (rise_at(mid) < rise ? lo : hi) = mid;
    }
    e.limit_95 = value + away * hi;
    b->block[j] = value;
  }
  cost();  // the lag's cache back at the estimates
}

void Summarise(const IdentifyProblem& b, const std::vector<double>& r, IdentifyResult* res) {
  const int channels = static_cast<int>(b.channels.size());
  res->channels = b.channels;
  res->rms.assign(channels, 0.0);
  const int n = static_cast<int>(r.size()) / channels;
  for (int k = 0; k < n; ++k) {
    for (int c = 0; c < channels; ++c) res->rms[c] += r[k * channels + c] * r[k * channels + c];
  }
  res->rms_whitened.resize(channels);
  for (int c = 0; c < channels; ++c) {
    res->rms_whitened[c] = std::sqrt(res->rms[c] / n);
    res->rms[c] = res->rms_whitened[c] * b.channel_sigma[c];
  }
  for (ParameterEstimate& e : res->estimates) {
    const std::string name = RobotParamName(e.param);
    if (e.at_bound) {
      const bool no_lag = e.param == kActuatorTau && e.at_lower && e.value <= kIdealLag;
      res->warnings.push_back(fmt::format(
          "{} is at its {} bound {}, {} {:.3g} at 95 % (one-sided, the others held){}", name, e.at_lower ? "lower" : "upper",
          e.value, e.at_lower ? "below" : "above", e.limit_95,
          no_lag ? ": the motor does not lag measurably" : ": the fit pushes against the bound; widen it if it is not physical"));
      continue;
    }
    const double rel = e.std_dev / std::max(std::abs(e.value), 1e-300);
    const bool bias = e.param >= kBiasAlpha && e.param < kActuatorTau;  // near 0 by nature: its std is what counts
    if (rel > kPoorlyDetermined && !bias) {
      res->warnings.push_back(fmt::format("{} is poorly determined: {:.4g} +- {:.2g} ({})", name, e.value, e.std_dev, e.RelativeStd()));
    }
  }
}

}  // namespace twbmr
