// Every seed twbmr derives, in one place: from the seed a job (or a
// command) gives, what the numbers are for, and an index. Tuning and
// verification draw their plants and their sensors' noise from disjoint
// streams, so that a set is never verified on the noise it was tuned on.
#pragma once

#include <cstdint>

namespace twbmr {

enum class Stream { kTuning, kVerification };

namespace seeds {

// SplitMix64's finaliser: a bijection of 64-bit words that scatters
// neighbouring inputs.
inline std::uint64_t Mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// The first seed of a stream: tuning's is the given seed itself (sample j
// is seed + j, as jobs have always been read); verification's is that seed
// scattered, whose million samples meet tuning's only with probability
// about 1e-13.
inline std::uint64_t StreamBase(std::uint64_t seed, Stream stream) {
  return stream == Stream::kTuning ? seed : Mix(seed ^ 0x7665726966790000ull);  // "verify"
}

}  // namespace seeds

// The generator of plant sample j's draw, from uncertainty.seed (or
// robustness --seed).
inline std::uint64_t PlantSeed(std::uint64_t uncertainty_seed, Stream stream, int j) {
  return seeds::StreamBase(uncertainty_seed, stream) + static_cast<std::uint64_t>(j);
}

// The sensors' noise of plant sample j's run, from the scenario's sensors.seed.
inline std::uint64_t NoiseSeed(std::uint64_t sensors_seed, Stream stream, int j) {
  return seeds::StreamBase(sensors_seed, stream) + static_cast<std::uint64_t>(j);
}

// The tuner's: the random start point of (stage, start), the seed of a
// start in a halving round, where a fork of a round begins, and the seed of
// the i-th optimizer of a start.
inline std::uint64_t StartPointSeed(std::uint64_t tuning_seed, int stage, int start) {
  return tuning_seed * 1000003ull + static_cast<std::uint64_t>(stage) * 1009ull + static_cast<std::uint64_t>(start);
}
// Scattered, so that no two (stage, start, round) of a tuning share a seed.
inline unsigned long RoundSeed(unsigned long tuning_seed, int stage, int start, int round) {
  return seeds::Mix(StartPointSeed(tuning_seed, stage, start) ^ 0x726f756e64000000ull ^  // "round"
                    static_cast<std::uint64_t>(round) << 32);
}
// Where fork `start` of a halving round begins around its survivor's best.
inline std::uint64_t ForkPointSeed(std::uint64_t tuning_seed, int stage, int start, int round) {
  return seeds::Mix(StartPointSeed(tuning_seed, stage, start) ^ (static_cast<std::uint64_t>(round) << 48));
}
inline unsigned long OptimizerSeed(unsigned long start_seed, std::size_t optimizer) {
  return start_seed * 7919 + optimizer;
}

// A synthetic log's, from log.seed: its own noise and outliers take the seed
// itself; its sample clock's jitter a stream apart, so that changing how
// much noise a log has does not move its sample times.
inline std::uint64_t LogNoiseSeed(std::uint64_t log_seed) { return log_seed; }
inline std::uint64_t LogClockSeed(std::uint64_t log_seed) {
  return seeds::Mix(log_seed ^ 0x636c6f636b000000ull);  // "clock"
}

}  // namespace twbmr
