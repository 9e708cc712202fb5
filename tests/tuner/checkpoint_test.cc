// The checkpoint appended as a run goes: what a killed run leaves is read
// back as the rows it had finished, a line cut by the kill is not one, and a
// resumed run appends after the rows it keeps.
#include "tuner/checkpoint.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "base/input_error.h"

namespace twbmr {
namespace {

std::string Temp(const std::string& name) { return ::testing::TempDir() + "/twbmr_checkpoint_" + name; }

std::string Text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Rows with exact bits that decimal text would not keep.
std::vector<HistoryRow> Rows(int stage, int n) {
  std::vector<HistoryRow> rows;
  for (int i = 0; i < n; ++i) {
    rows.push_back({stage, i % 3 - 1, i, 1.0 / (i + 3), i % 2 ? "completed" : "fell@0.25s",
                    {0.1 * i, -1.0 / 7, 5e-324, 1e300}});
  }
  return rows;
}

void ExpectSameRows(const std::vector<HistoryRow>& got, const std::vector<HistoryRow>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].stage, want[i].stage) << i;
    EXPECT_EQ(got[i].start, want[i].start) << i;
    EXPECT_EQ(got[i].evaluation, want[i].evaluation) << i;
    EXPECT_EQ(got[i].cost, want[i].cost) << i;
    EXPECT_EQ(got[i].outcome, want[i].outcome) << i;
    EXPECT_EQ(got[i].z, want[i].z) << i;
  }
}

TEST(Checkpoint, RowsAppendedAsTheyComeReadBackWithTheirBits) {
  const std::string path = Temp("appended.csv");
  const std::vector<HistoryRow> rows = Rows(0, 25);
  {
    CheckpointLog log(path, "abc", 7, false);
    for (const HistoryRow& r : rows) log.Append(r);
    // No close and no final rewrite: what a killed run leaves.
    ExpectSameRows(ReadCheckpoint(path, "abc", 7), rows);
  }
  EXPECT_THROW(ReadCheckpoint(path, "abc", 8), InputError);  // another seed
}

TEST(Checkpoint, ALineCutByAKillIsDroppedAndResumingAppendsAfterTheKeptRows) {
  const std::string path = Temp("cut.csv");
  const std::vector<HistoryRow> rows = Rows(1, 10);
  {
    CheckpointLog log(path, "abc", 7, false);
    for (const HistoryRow& r : rows) log.Append(r);
  }
  // Cut the last row in the middle, as a kill during its write would.
  const std::string whole = Text(path);
  ASSERT_EQ(::truncate(path.c_str(), static_cast<off_t>(whole.size() - 20)), 0);
  const std::vector<HistoryRow> kept(rows.begin(), rows.end() - 1);
  ExpectSameRows(ReadCheckpoint(path, "abc", 7), kept);
  // A resumed run appends its new rows on a fresh line.
  const std::vector<HistoryRow> more = Rows(2, 3);
  {
    CheckpointLog log(path, "abc", 7, true);
    for (const HistoryRow& r : more) log.Append(r);
  }
  std::vector<HistoryRow> all = kept;
  all.insert(all.end(), more.begin(), more.end());
  ExpectSameRows(ReadCheckpoint(path, "abc", 7), all);
}

TEST(Checkpoint, AFolderThatCannotBeWrittenIsSaidBeforeAnyWork) {
  EXPECT_THROW(CheckpointLog(Temp("no_such_folder") + "/x/checkpoint.csv", "abc", 7, false), InputError);
}

}  // namespace
}  // namespace twbmr
