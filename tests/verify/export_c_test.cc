// Software in the loop: the controller `twbmr export --format c` writes is
// compiled by the system's C compiler in strict C99 and as C++11, fed the
// readings and references of the simulator's own runs, and its torques are
// compared step by step with the simulator's controller, a separate
// implementation of the same law (the lanes' vector code).
#include <fcntl.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "base/private_folder.h"
#include "base/program.h"
#include "io/atomic_file.h"
#include "io/gain_export.h"
#include "verify/export_check.h"

namespace twbmr {
namespace {

const std::string kSource = TWBMR_SOURCE_DIR;
const std::string kJob = kSource + "/tests/data/export_c/job.yaml";
const std::string kGains = kSource + "/tests/data/export_c/gains.yaml";
constexpr double kTolerance = 1e-9;  // relative, or N m below 1 N m

// In closed loop the compiled controller's runs end as the simulator's and
// settle within two samples of them, their steady torque rates within
// `relative` of them.
void ExpectSameClosedLoop(const ExportCheck& check, const std::string& what, double relative) {
  ASSERT_EQ(check.closed_loop.size(), check.scenarios.size()) << what;
  for (const ClosedLoopRun& r : check.closed_loop) {
    EXPECT_EQ(r.exported.outcome, r.simulator.outcome) << what << ", " << r.scenario;
    EXPECT_NEAR(r.exported.settle_all, r.simulator.settle_all, 2.1e-3) << what << ", " << r.scenario;
    EXPECT_NEAR(r.exported.chatter_u1_late, r.simulator.chatter_u1_late, relative * r.simulator.chatter_u1_late)
        << what << ", " << r.scenario;
  }
}

// Checks c in both languages; every scenario must have run most of its rows.
void ExpectMatchesSimulator(const DeployedController& c, const Job& job, const std::string& what) {
  for (const CompileCommand& command : {StrictC99("cc"), AsCpp11("c++")}) {
    const ExportCheck check = CheckCController(c, job, "hid", CPrecision::kDouble, command);
    ASSERT_TRUE(check.compiled) << what << " with " << command[1] << ": " << check.problem;
    ASSERT_EQ(check.problem, "") << what;
    ASSERT_FALSE(check.scenarios.empty());
    for (const ScenarioReplay& s : check.scenarios) {
      EXPECT_GT(s.rows, 1000) << what << ", " << s.scenario << ": the run ended early, so little was compared";
      EXPECT_LE(s.max_relative, kTolerance) << what << " (" << command[1] << "), scenario " << s.scenario
                                            << ": largest torque difference " << s.max_difference << " N m";
    }
    ExpectSameClosedLoop(check, what, 1e-6);
  }
}

// Every gain set the project ships, with its job.
TEST(ExportedC, EveryShippedSetMatchesTheSimulator) {
  struct Shipped {
    std::string gains, job;  // job "" : the one the gain file names
  };
  const std::vector<Shipped> sets = {
      {kSource + "/reports/paper/gains.yaml", ""},
      {kSource + "/reports/robot/gains.yaml", ""},
      {kSource + "/reports/paper/compare/hsmc/seeds/seed_1/gains.yaml", ""},
      {kSource + "/configs/sets/robot_ideal_actuator.yaml", kSource + "/configs/robot.yaml"},
  };
  for (const Shipped& s : sets) {
    Job job;
    const DeployedController c = DeployGainFile(s.gains, s.job, "", "", &job);
    ExpectMatchesSimulator(c, job, s.gains);
  }
}

// The options the generated code writes differently: each one's branch is
// compiled and checked in the loop.
TEST(ExportedC, EveryOptionOfTheControllerMatchesTheSimulator) {
  const std::vector<std::pair<std::string, std::function<void(ControllerOptions*)>>> variants = {
      {"as in the job", [](ControllerOptions*) {}},
      {"HSMC", [](ControllerOptions* o) { o->type = ControllerType::kHsmc; }},
      {"sgn, no boundary layer", [](ControllerOptions* o) { o->boundary_layer = 0; }},
      {"no torque limit", [](ControllerOptions* o) { o->torque_limit.reset(); }},
      {"a tighter torque limit", [](ControllerOptions* o) { o->torque_limit = 30; }},
      {"every channel filtered", [](ControllerOptions* o) { o->lowpass = {30, 30, 60, 200, 40, 160, 120}; }},
      {"no filter", [](ControllerOptions* o) { o->lowpass = {}; }},
      {"q1/p1 = 3/5, q2/p2 = 7/9, eps 1e-4", [](ControllerOptions* o) {
         o->q1 = 3, o->p1 = 5, o->q2 = 7, o->p2 = 9, o->eps = 1e-4;
       }},
      {"Ts = 2 ms", [](ControllerOptions* o) { o->Ts = 2e-3; }},
  };
  for (const auto& [what, change] : variants) {
    Job job;
    DeployedController c = DeployGainFile(kGains, kJob, "", "", &job);
    change(&c.controller);
    ExpectMatchesSimulator(c, job, what);
  }
}

// Single precision: the same law, so torques agree to float's rounding.
TEST(ExportedC, FloatCompilesAndStaysWithinSinglePrecisionOfTheSimulator) {
  Job job;
  const DeployedController c = DeployGainFile(kGains, kJob, "", "", &job);
  const ExportCheck check = CheckCController(c, job, "hid", CPrecision::kFloat, StrictC99("cc"));
  ASSERT_TRUE(check.compiled) << check.problem;
  // float carries 24 bits (6e-8 relative); the backward differences over Ts
  // divide a rounding of V_r by 1e-3, so 1e-2 relative bounds a float law
  // and any wrong function or constant exceeds it.
  EXPECT_LT(check.MaxRelative(), 1e-2);
  EXPECT_GT(check.MaxRelative(), 1e-9) << "the float code computes in double";
  // In the loop float's rounding moves the steady torque rate by far less than a percent.
  ExpectSameClosedLoop(check, "float", 1e-2);
}

// The gain file's path and its recorded cost are the only text of a file
// that reaches the code, inside comments: quotes, line breaks, `*/` and
// trigraphs there must neither end a comment nor break the build.
TEST(ExportedC, HostileTextInTheGainFileStaysInsideComments) {
  const PrivateFolder dir("/tmp", "twbmr-hostile");
  // A path holds `*/` where a folder's name ends in `*`.
  const std::string folder = dir.path() + "/we\"ird\n*/ int injected_a; /* ?\?";
  std::filesystem::create_directories(folder);
  const std::string name = folder + "/\n.yaml";
  std::ifstream in(kGains);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text += "cost: \"1 */ int injected_b; /*\\n\\\" ?\?/\"\n";
  WriteFileAtomically(name, text);
  Job job;
  const DeployedController c = DeployGainFile(name, kJob, "", "", &job);
  const CController code = FormatCController(c, "hid", CPrecision::kDouble);
  for (const std::string& file : {code.header, code.source}) {
    const std::size_t comment_end = file.find("*/");
    ASSERT_NE(comment_end, std::string::npos);
    EXPECT_EQ(file.find("injected", comment_end), std::string::npos) << "text after the first comment:\n" << file;
    EXPECT_EQ(file.substr(0, comment_end).find("??"), std::string::npos);
  }
  const ExportCheck check = CheckCController(c, job, "hid", CPrecision::kDouble, StrictC99("cc"));
  EXPECT_TRUE(check.compiled) << check.problem;
  EXPECT_LE(check.MaxRelative(), kTolerance);
}

// The header names every entry of the interface's vectors in the order the
// model fixes (docs/model.md §1 for the state; x_d, y_d, beta_d, V_d,
// V_d_dot, beta_dot_d for the reference), and the interface is declared
// with those names, not with bare sizes.
TEST(ExportedC, TheHeaderNamesEveryEntryOfItsVectors) {
  Job job;
  const DeployedController c = DeployGainFile(kGains, kJob, "", "", &job);
  const std::string header = FormatCController(c, "bal", CPrecision::kDouble).header;
  const char* reading[] = {"X", "Y", "BETA", "ALPHA", "V", "ALPHA_DOT", "BETA_DOT"};
  for (int i = 0; i < 7; ++i) {
    EXPECT_NE(header.find("bal_READING_" + std::string(reading[i]) + " = " + std::to_string(i) + ","), std::string::npos)
        << reading[i];
  }
  const char* reference[] = {"X_D", "Y_D", "BETA_D", "V_D", "V_D_DOT", "BETA_DOT_D"};
  for (int i = 0; i < 6; ++i) {
    EXPECT_NE(header.find("bal_REFERENCE_" + std::string(reference[i]) + " = " + std::to_string(i) + ","), std::string::npos)
        << reference[i];
  }
  EXPECT_NE(header.find("bal_TORQUE_L = 0,"), std::string::npos);
  EXPECT_NE(header.find("bal_TORQUE_R = 1,"), std::string::npos);
  EXPECT_NE(header.find("const double reading[bal_READING_SIZE], const double reference[bal_REFERENCE_SIZE]"),
            std::string::npos)
      << header;
  EXPECT_EQ(header.find("reading[7]"), std::string::npos);
}

// The C++ header of constants links in a program of two translation units
// that index its arrays at run time and bind its values to references, in
// every standard from C++11 on (a static constexpr member would need a
// definition before C++17).
TEST(ExportedCppHeader, LinksUnderEveryStandardFromCpp11) {
  Job job;
  const DeployedController c = DeployGainFile(kGains, kJob, "", "", &job);
  const PrivateFolder dir("/tmp", "twbmr-header");
  WriteFileAtomically(dir.path() + "/robot_gains.h", FormatExport(c, ExportFormat::kCpp, "robot_gains"));
  WriteFileAtomically(dir.path() + "/a.cc", "#include <algorithm>\n#include \"robot_gains.h\"\n"
                                            "double Filtered(int i) { return robot_gains::Filter::a[i] * "
                                            "std::max(robot_gains::Gains::kx, robot_gains::Controller::Ts); }\n");
  WriteFileAtomically(dir.path() + "/main.cc", "#include \"robot_gains.h\"\ndouble Filtered(int i);\n"
                                               "int main(int argc, char**) {\n  const double& k = robot_gains::kGains[argc];\n"
                                               "  return Filtered(argc) + k + robot_gains::TunedAgainst::bias[argc] > 0 ? 0 : 1;\n}\n");
  for (const char* standard : {"-std=c++11", "-std=c++14", "-std=c++17", "-std=c++20"}) {
    const std::string log = dir.path() + "/build.log";
    const int fd = OpenRegularFile(log, O_WRONLY | O_CREAT | O_TRUNC);
    const ProgramResult built =
        RunProgram({"c++", standard, "-Wall", "-Wextra", "-Werror", "-pedantic", "-O0", "a.cc", "main.cc", "-o", "linked"},
                   dir.path(), fd);
    ::close(fd);
    std::ifstream out(log);
    EXPECT_EQ(built.exit_status, 0) << standard << ": " << built.problem << "\n" << out.rdbuf();
    const ProgramResult ran = RunProgram({dir.path() + "/linked"}, dir.path(), 2);
    EXPECT_EQ(ran.exit_status, 0) << standard;
  }
}

}  // namespace
// A motor on a plain duty: the exported NAME_duty gives, at every row, the
// duty that makes the motor's T_s d - k omega the controller's torque at the
// wheel speeds of the filtered reading (computed here from the simulator's
// readings and filter), on a circle and in balance.
TEST(ExportedC, TheDutyOfAVoltageDriveCompensatesTheBackEmfOfTheFilteredReading) {
  Job job;
  const DeployedController c = DeployGainFile(kSource + "/reports/paper/gains.yaml", kSource + "/tests/data/export_voltage.yaml",
                                        "", "", &job);
  ASSERT_TRUE(c.tuned.motor.present);
  ASSERT_EQ(c.tuned.motor.drive, MotorDrive::kVoltage);
  const ExportCheck check = CheckCController(c, job, "volt", CPrecision::kDouble, StrictC99("cc"));
  ASSERT_TRUE(check.compiled) << check.problem;
  ASSERT_TRUE(check.problem.empty()) << check.problem;
  ASSERT_EQ(check.scenarios.size(), 2u);
  for (const ScenarioReplay& s : check.scenarios) EXPECT_LE(s.max_duty_difference, 1e-9) << s.scenario;
}

}  // namespace twbmr
