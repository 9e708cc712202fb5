// The amplitude spectrum against signals whose spectrum is known: a mean and
// sinusoids on bins show as their own amplitudes, and nothing elsewhere.
#include <cmath>

#include <gtest/gtest.h>

#include "report/spectrum.h"

namespace {

TEST(Spectrum, SinusoidsOnBinsShowTheirAmplitudesAndNothingElse) {
  const double Ts = 1e-3;
  const int n = 1000;  // 1 s: bins every 1 Hz
  std::vector<double> x(n);
  for (int k = 0; k < n; ++k) {
    const double t = k * Ts;
    x[k] = 2.0 + 3.0 * std::sin(2 * M_PI * 50 * t + 0.3) + 0.5 * std::cos(2 * M_PI * 120 * t);
  }
  const std::vector<twbmr::SpectrumLine> s = twbmr::AmplitudeSpectrum(x, Ts);
  ASSERT_EQ(s.size(), 501u);
  EXPECT_DOUBLE_EQ(s[500].frequency, 500.0);  // Nyquist
  for (const twbmr::SpectrumLine& line : s) {
    const double want = line.frequency == 0 ? 2.0 : line.frequency == 50 ? 3.0 : line.frequency == 120 ? 0.5 : 0.0;
    EXPECT_NEAR(line.amplitude, want, 1e-9) << line.frequency << " Hz";
  }
}

TEST(Spectrum, AlternatingSignAtNyquistIsNotDoubled) {
  std::vector<double> x(64);
  for (int k = 0; k < 64; ++k) x[k] = k % 2 ? -1.5 : 1.5;
  const auto s = twbmr::AmplitudeSpectrum(x, 0.01);
  EXPECT_NEAR(s.back().amplitude, 1.5, 1e-12);
  EXPECT_NEAR(s.back().frequency, 50.0, 1e-12);
  EXPECT_NEAR(s.front().amplitude, 0.0, 1e-12);
}

}  // namespace
