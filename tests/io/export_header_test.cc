// The header `twbmr export --format cpp` writes for firmware, compiled here:
// its values are usable in constant expressions, and each equals, to the bit,
// what yaml-cpp reads from the gain file and the job (the compiler's decimal
// reading against the library's).
#include <cstdint>
#include <cstring>

#include <gtest/gtest.h>

#include "exported/exported_gains.h"
#include "io/job_reader.h"

namespace {

// A firmware build can check its header at compile time.
static_assert(exported::kNumGains == 13);
static_assert(exported::kGains[0] == exported::kx && exported::kGains[12] == exported::zeta);
static_assert(exported::c1 == 0x1.5555555555555p-2, "1/3 to the last bit");
static_assert(exported::kx == 0x1.4f8b588e368f1p-17, "1e-05 to the last bit");
static_assert(exported::c2 == 0x0.0000000000001p-1022, "the smallest subnormal");
static_assert(!exported::is_ftsmc && exported::has_torque_limit);
static_assert(exported::q1 == 3 && exported::p1 == 5 && exported::q2 == 7 && exported::p2 == 9);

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
  EXPECT_EQ(Bits(exported::boundary_layer), Bits(*file.boundary_layer));
  EXPECT_EQ(Bits(exported::eps), Bits(*file.eps));
}

TEST(ExportedHeader, OptionsAreTheJobsAndThePlantTheTunedOne) {
  const twbmr::Job job = twbmr::LoadJob(kJob);
  EXPECT_EQ(Bits(exported::Ts), Bits(job.controller.Ts));
  EXPECT_EQ(Bits(exported::torque_limit), Bits(*job.controller.torque_limit));
  const twbmr::PlantParams plant = *twbmr::ReadGainFile(kGains).plant;
  const double header_plant[] = {exported::plant::D,   exported::plant::L,   exported::plant::R,   exported::plant::m_p,
                                 exported::plant::m_w, exported::plant::J,   exported::plant::K,   exported::plant::I_A,
                                 exported::plant::I_B, exported::plant::I_C, exported::plant::g,   exported::plant::c};
  for (int i = 0; i < twbmr::kNumPlantParams; ++i) {
    EXPECT_EQ(Bits(header_plant[i]), Bits(twbmr::PlantParamAt(plant, i))) << twbmr::kPlantParamNames[i];
  }
}

}  // namespace
