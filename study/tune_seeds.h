// `twbmr tune JOB --seeds N`: N independent tunings of the job from seeds S,
// S+1, ..., S+N-1 (S: --seed, else the job's), each into DIR/seeds/seed_S/;
// the best of them (the least final cost, the lower seed on a tie) is the
// result, its gains.yaml, history.csv and starts.csv copied into DIR, and
// DIR/seeds.csv tabulates every seed's final cost, its stages' costs and the
// metrics the last stage's cost reads, per scenario. How far apart the seeds
// end is how much a user may trust one tuning.
#pragma once

#include <string>
#include <vector>

#include "study/tune_folder.h"

namespace twbmr {

// One seed's tuning, as a study of seeds tabulates it.
struct SeedRow {
  unsigned long long seed = 0;
  TuneOutcome outcome;
};

// The tunings of seeds base, base+1, ... of `job` into DIR/seeds/seed_S
// (spec.out or tune_out), each as TuneJobIntoFolder, continuing a folder
// that holds a checkpoint of the same job and seed; stops early when one is
// interrupted.
std::vector<SeedRow> TuneEachSeed(const Job& job, const std::string& job_hash, const TuneFolderSpec& spec, int seeds);

// The index of the best row: the least final cost, the lower seed on a tie.
std::size_t BestSeed(const std::vector<SeedRow>& rows);

// DIR/seeds.csv's text; the table printed (best, median, worst and the
// spread in per cent of the best).
std::string FormatSeedsCsv(const Job& job, const std::vector<SeedRow>& rows);
std::string FormatSeedsTable(const std::vector<SeedRow>& rows);

// The whole of `tune --seeds N`; the exit status.
int TuneSeeds(const Job& job, const std::string& job_hash, const TuneFolderSpec& spec);

}  // namespace twbmr
