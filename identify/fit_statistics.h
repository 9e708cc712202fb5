// The statistics of a solved identification problem: the information the
// Jacobian holds about the free parameters, the identifiability check, the
// covariance and the residuals' summary. Internal to identify/.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "identify/identifier.h"
#include "identify/identify_problem.h"

namespace twbmr {

// What the Jacobian at the solution says about the free parameters.
struct Information {
  Eigen::MatrixXd H;     // J'J reduced onto the free parameters (segment states eliminated)
  Eigen::MatrixXd score_covariance;  // HAC estimate of the score covariance (equation error), else empty
  std::vector<double> residuals;
};

Information EvaluateInformation(IdentifyProblem* b, const IdentifySpec& spec);

// Throws NotIdentifiable for a direction the fit cannot see; returns the
// condition number of the Jacobian in relative units. A lag the fit drove
// to the ideal actuator is not asked about: its derivative vanishes there
// by construction, and Summarise says it ended at its bound.
double CheckIdentifiable(const IdentifySpec& spec, const Eigen::MatrixXd& H, const double* theta, IdentifyResult* res);

void ComputeCovariance(IdentifyProblem* b, const IdentifySpec& spec, const Information& info, IdentifyResult* res);

// How the free estimates move with parameters the fit holds fixed, to first
// order at the solution: S = -(J'J)^-1 J'B, the free parameters' rows, where
// J is the residuals' Jacobian in every parameter the fit moves (segment
// states included) and B their derivatives in the fixed ones, by central
// differences of the residuals. fixed: plant parameter indices.
Eigen::MatrixXd FixedSensitivity(IdentifyProblem* b, const IdentifySpec& spec, const std::vector<int>& fixed);

// Adds the considered parameters' part S P S' to the estimates' covariance
// (spec.consider), and, without any, a warning naming the fixed inertia
// (a CAD value) whose 10 % error moves the estimates most in units of their
// std, where it moves one by more than its std.
void ConsiderFixedParameters(IdentifyProblem* b, const IdentifySpec& spec, IdentifyResult* res);

// The RMS residual per channel, and warnings for estimates at a bound or
// poorly determined.
// For each free parameter at a bound: at_bound, which bound, and the
// one-sided 95 % limit on the other side, where the cost with the others
// held has risen by half the chi-square(1) 90 % quantile.
void LimitsAtBounds(IdentifyProblem* b, const IdentifySpec& spec, IdentifyResult* res);

void Summarise(const IdentifyProblem& b, const std::vector<double>& r, IdentifyResult* res);


}  // namespace twbmr
