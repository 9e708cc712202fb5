// The header `twbmr export --format cpp` writes for firmware, compiled here:
// its values are usable in constant expressions, and each equals, to the bit,
// what yaml-cpp reads from the gain file and the job (the compiler's decimal
// reading against the library's).
#include <cstdint>
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "exported/exported_gains.h"
#include "core/lowpass.h"
#include "io/job_reader.h"

namespace {

// A firmware build can check its header at compile time.
static_assert(exported::kNumGains == 13);
static_assert(exported::kGains[0] == exported::Gains::kx && exported::kGains[12] == exported::Gains::zeta);
static_assert(exported::Gains::c1 == 0x1.5555555555555p-2, "1/3 to the last bit");
static_assert(exported::Gains::kx == 0x1.4f8b588e368f1p-17, "1e-05 to the last bit");
static_assert(exported::Gains::c2 == 0x0.0000000000001p-1022, "the smallest subnormal");
static_assert(!exported::Controller::is_ftsmc && exported::Controller::has_torque_limit);
static_assert(exported::Controller::q1 == 3 && exported::Controller::p1 == 5 && exported::Controller::q2 == 7 &&
              exported::Controller::p2 == 9);

std::uint64_t Bits(double x) {
  std::uint64_t b = 0;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

const std::string kGains = std::string(TWBMR_SOURCE_DIR) + "/tests/data/export/gains.yaml";
const std::string kJob = std::string(TWBMR_SOURCE_DIR) + "/tests/data/export/job.yaml";

TEST(ExportedHeader, GainsAreTheGainFilesToTheBit) {
  const twbmr::GainFile file = twbmr::ReadGainFile(kGains);
  const auto want = file.gains.ToArray();
  for (int i = 0; i < twbmr::kNumGains; ++i) EXPECT_EQ(Bits(exported::kGains[i]), Bits(want[i])) << twbmr::kGainNames[i];
  EXPECT_EQ(Bits(exported::Controller::boundary_layer), Bits(*file.boundary_layer));
  EXPECT_EQ(Bits(exported::Controller::eps), Bits(*file.eps));
}

TEST(ExportedHeader, OptionsAreTheJobsAndThePlantTheTunedOne) {
  const twbmr::Job job = twbmr::LoadJob(kJob);
  EXPECT_EQ(Bits(exported::Controller::Ts), Bits(job.controller.Ts));
  EXPECT_EQ(Bits(exported::Controller::torque_limit), Bits(*job.controller.torque_limit));
  const twbmr::PlantParams plant = *twbmr::ReadGainFile(kGains).plant;
  const double header_plant[] = {exported::Plant::D,   exported::Plant::L,   exported::Plant::R,   exported::Plant::m_p,
                                 exported::Plant::m_w, exported::Plant::J,   exported::Plant::K,   exported::Plant::I_A,
                                 exported::Plant::I_B, exported::Plant::I_C, exported::Plant::g,   exported::Plant::c};
  for (int i = 0; i < twbmr::kNumPlantParams; ++i) {
    EXPECT_EQ(Bits(header_plant[i]), Bits(twbmr::PlantParamAt(plant, i))) << twbmr::kPlantParamNames[i];
  }
}

// Firmware running the exported filter on a fixed sequence of what it is
// handed gets, to the bit, what the simulator's controller sees.
TEST(ExportedHeader, TheFilterIsTheSimulatorsOnAFixedSequence) {
  const twbmr::GainFile file = twbmr::ReadGainFile(kGains);
  const twbmr::Job job = twbmr::LoadJob(kJob);
  ASSERT_TRUE(file.lowpass.has_value());
  // docs/model.md §12: y_0 = h_0, y_k = y_{k-1} + a (h_k - y_{k-1}), a = 1 - exp(-2 pi f Ts).
  twbmr::State want;
  double y[exported::Filter::kChannels] = {};
  for (int k = 0; k < 500; ++k) {
    twbmr::State h;
    for (int i = 0; i < twbmr::kStateSize; ++i) h[i] = std::sin(0.37 * k + i) + (k % 7 == 0 ? 0.5 : 0.0);
    for (int i = 0; i < twbmr::kStateSize; ++i) {
      const double a = 1 - std::exp(-2 * M_PI * (*file.lowpass)[i] * job.controller.Ts);
      want[i] = k == 0 || (*file.lowpass)[i] == 0 ? h[i] : want[i] + a * (h[i] - want[i]);
    }
    for (int i = 0; i < exported::Filter::kChannels; ++i) {
      y[i] = k == 0 ? h[i] : y[i] + exported::Filter::a[i] * (h[i] - y[i]);
      // An unfiltered channel (a = 1) passes h through; so does the firmware's line to round-off.
      if (exported::Filter::cutoff_hz[i] > 0) {
        EXPECT_EQ(Bits(y[i]), Bits(want[i])) << "sample " << k << ", channel " << twbmr::kStateNames[i];
      } else {
        EXPECT_EQ(want[i], h[i]);
      }
    }
  }
  // The cutoffs are the gain file's, a channel not named is unfiltered.
  for (int i = 0; i < twbmr::kStateSize; ++i) EXPECT_EQ(exported::Filter::cutoff_hz[i], (*file.lowpass)[i]);
  EXPECT_GT(exported::Filter::a[5], 0.0);
  EXPECT_LT(exported::Filter::a[5], 1.0);
}

}  // namespace
