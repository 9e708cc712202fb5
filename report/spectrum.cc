#include "report/spectrum.h"

#include <complex>
#include <cmath>

#include <fftw3.h>

namespace twbmr {

std::vector<SpectrumLine> AmplitudeSpectrum(const std::vector<double>& x, double Ts) {
  const int n = static_cast<int>(x.size());
  if (n == 0) return {};
  std::vector<double> in(x);
  std::vector<std::complex<double>> out(static_cast<std::size_t>(n / 2 + 1));
  // FFTW_ESTIMATE: no timing measurements, so the plan (and the result) is the same on every run.
  fftw_plan plan = fftw_plan_dft_r2c_1d(n, in.data(), reinterpret_cast<fftw_complex*>(out.data()), FFTW_ESTIMATE);
  fftw_execute(plan);
  fftw_destroy_plan(plan);
  std::vector<SpectrumLine> lines;
  for (int k = 0; k <= n / 2; ++k) {
    // Both halves of the two-sided spectrum fold onto k, but for 0 and Nyquist.
    const double fold = (k == 0 || 2 * k == n) ? 1.0 : 2.0;
    lines.push_back({k / (n * Ts), fold * std::abs(out[static_cast<std::size_t>(k)]) / n});
  }
  return lines;
}

}  // namespace twbmr
