// The amplitude spectrum of a sampled signal (FFTW's real-to-complex
// transform): where a torque's chatter sits in frequency.
#pragma once

#include <vector>

namespace twbmr {

struct SpectrumLine {
  double frequency;  // Hz
  double amplitude;  // of the sinusoid at that frequency, in the signal's unit
};

// The single-sided amplitude spectrum of x sampled every Ts: a sinusoid of
// amplitude A on a bin shows as A there (the mean as itself at 0 Hz). Lines
// 0 .. n/2 of an n-sample signal, at k / (n Ts).
std::vector<SpectrumLine> AmplitudeSpectrum(const std::vector<double>& x, double Ts);

}  // namespace twbmr
