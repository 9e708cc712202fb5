// The job reference (docs/jobs.md, io/job_keys.h) against the readers: every
// key a reader looks for in a job is documented, every documented key is
// looked for, and docs/jobs.md is the table as it stands.
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include <gtest/gtest.h>

#include "io/job_keys.h"
#include "io/job_reader.h"
#include "io/yaml_reader.h"

namespace {

using namespace twbmr;

const std::string kSource = TWBMR_SOURCE_DIR;

std::set<std::tuple<std::string, std::string, std::string>>& Seen() {
  static std::set<std::tuple<std::string, std::string, std::string>> seen;
  return seen;
}

void Watch(const std::string& file, const std::string& place, const std::string& key) { Seen().insert({file, place, key}); }

// The jobs of the repository: the shipped ones, the tests' and the one that
// names every key.
std::vector<std::string> Jobs() {
  std::vector<std::string> jobs = {kSource + "/tests/data/every_key.yaml"};
  for (const char* dir : {"/configs", "/tests/data"}) {
    for (const auto& e : std::filesystem::directory_iterator(kSource + dir)) {
      if (e.path().extension() != ".yaml") continue;
      std::ifstream in(e.path());
      std::stringstream text;
      text << in.rdbuf();
      // Jobs, not gain sets, identification results or regression files.
      if (text.str().find("\nscenarios:") != std::string::npos) jobs.push_back(e.path().string());
    }
  }
  return jobs;
}

TEST(JobReference, TheReadersLookForEveryDocumentedKeyAndNoOther) {
  SetKeyObserver(Watch);
  for (const std::string& job : Jobs()) {
    EXPECT_NO_THROW(LoadJob(job)) << job;
  }
  SetKeyObserver(nullptr);
  std::set<const JobKey*> looked_for;
  std::set<std::string> jobs;
  for (const std::string& j : Jobs()) jobs.insert(j);
  for (const auto& [file, place, key] : Seen()) {
    if (!jobs.count(file)) continue;  // another kind of file a job points at
    const JobKey* k = FindJobKey(place, key);
    EXPECT_NE(k, nullptr) << "the reader looks for '" << key << "' at '" << place << "' (" << file
                          << "), the job reference does not list it";
    if (k) looked_for.insert(k);
  }
  for (const JobKey& k : JobKeys()) {
    EXPECT_TRUE(looked_for.count(&k)) << "the job reference lists '" << k.key << "' at '" << k.place
                                      << "', no reader looked for it in any job (add it to tests/data/every_key.yaml)";
  }
}

TEST(JobReference, AScenarioOverrideAndANamedGainAreDocumentedWhereTheirKindIs) {
  EXPECT_EQ(DocumentedPlace("scenarios[].controller"), "controller");
  EXPECT_EQ(DocumentedPlace("scenarios[].sensors.noise"), "sensors.noise");
  EXPECT_EQ(DocumentedPlace("tuning.stages[].free.c3"), "tuning.stages[].free.<gain>");
  EXPECT_EQ(DocumentedPlace("tuning.stages[].free.lowpass.alpha_dot"), "tuning.stages[].free.<gain>");
  EXPECT_EQ(DocumentedPlace("robustness.requirements.settle_all"), "tuning.stages[].cost.requirements.<metric>");
  EXPECT_EQ(FindJobKey("tuning.stages[].free", "no_such_gain"), nullptr);
}

TEST(JobReference, DocsJobsMdIsTheTable) {
  std::ifstream in(kSource + "/docs/jobs.md");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), FormatJobReference()) << "regenerate it: build/twbmr template --reference > docs/jobs.md";
}

}  // namespace
