// The results of a sweep folder: the state of a row, its outputs, sweep.csv and ensemble.csv.
#include "scenarios/sweep/sweep_results.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "sweep_test_support.hpp"

namespace fs = std::filesystem;

namespace subgrade::scenarios::sweep {
namespace {

using test::parse;

void write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

std::string summaryJson(double s_fmax, double s_end, double creep, double bal, double cv) {
  std::ostringstream s;
  s << "{\"plate\": {\"settlement_at_F_max_m\": " << s_fmax << ", \"settlement_end_m\": " << s_end
    << ", \"creep_m\": " << creep << ", \"settlement_at_F_max_from_seating_m\": " << 0.5 * s_fmax
    << "}, \"balance\": {\"hold_mean_relative_error\": " << bal
    << "}, \"tiles_force_cv_under_plate\": " << cv << ", \"layer\": {\"porosity\": 0.395}}";
  return s.str();
}

/// A finished row folder with made-up outputs (settlement scaled by `f`).
void finishedRow(const fs::path& folder, const SweepRow& row, double f, bool din) {
  write(folder / "config.toml", toToml(row.cfg));
  write(folder / "fixed/summary.json", summaryJson(0.005 * f, 0.006 * f, 1e-4, 2e-5, 1.5));
  write(folder / "viscoelastic/summary.json", summaryJson(0.009 * f, 0.01 * f, 2e-4, -1e-5, 0.4));
  if (din) write(folder / "fixed/ev.json", "{\"Ev1\": 1.1e7, \"Ev2\": 1.2e7, \"Ev2_Ev1\": 1.09}");
  write(folder / kTaskStatusFile, "exit_code 0\nwall_s 12.5\n");
}

class SweepResults : public ::testing::Test {
 protected:
  // One folder per test: ctest runs the tests of this fixture as parallel processes.
  fs::path dir = fs::path(::testing::TempDir()) /
                 (std::string("sweep_results_test_") +
                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
  void SetUp() override { fs::remove_all(dir); }
  void TearDown() override { fs::remove_all(dir); }
};

TEST_F(SweepResults, ARowIsOkFailedOrMissing) {
  const SweepTable t = parse("description preset particles.seed\na tiny 1\nb tiny 2\nc tiny 3\n");
  finishedRow(rowFolder(dir, t.rows[0]), t.rows[0], 1.0, true);
  write(rowFolder(dir, t.rows[1]) / kTaskStatusFile, "exit_code 3\nwall_s 1\n");
  write(rowFolder(dir, t.rows[1]) / kRowLog, "first\nplate-load: the run became unhealthy\n\n");
  const RowResult a = readRowResult(rowFolder(dir, t.rows[0]), t.rows[0].cfg);
  const RowResult b = readRowResult(rowFolder(dir, t.rows[1]), t.rows[1].cfg);
  const RowResult c = readRowResult(rowFolder(dir, t.rows[2]), t.rows[2].cfg);
  EXPECT_EQ(a.status, RowStatus::Ok);
  EXPECT_EQ(a.exit_code, 0);
  EXPECT_EQ(a.outputs[0], 0.005);
  EXPECT_EQ(a.outputs[5], 1.1e7);
  EXPECT_TRUE(std::isnan(a.outputs[kOutputsPerScenario + 5]));  // no viscoelastic ev.json
  EXPECT_EQ(a.wall_s, 12.5);
  EXPECT_EQ(b.status, RowStatus::Failed);
  EXPECT_EQ(b.exit_code, 3);
  EXPECT_EQ(lastLogLine(rowFolder(dir, t.rows[1])), "plate-load: the run became unhealthy");
  EXPECT_EQ(c.status, RowStatus::Missing);
  EXPECT_FALSE(c.exit_code);
  // A folder of another configuration under the row's name is not this row's result.
  EXPECT_FALSE(rowFinished(rowFolder(dir, t.rows[0]), t.rows[1].cfg));
}

TEST_F(SweepResults, SweepCsvFollowsTheContract) {
  const SweepTable t = parse("description preset particles.seed loading.F_max\na tiny 1 10000\n");
  finishedRow(rowFolder(dir, t.rows[0]), t.rows[0], 1.0, false);
  const std::string csv = sweepCsv(t, {readRowResult(rowFolder(dir, t.rows[0]), t.rows[0].cfg)});
  std::istringstream in(csv);
  std::string l1, l2, header, row;
  std::getline(in, l1);
  std::getline(in, l2);
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_EQ(l1, "# subgrade sweep results, 1 runs; SI units; '<key> [unit]' for swept keys:");
  EXPECT_EQ(l2, "# units: particles.seed [-], loading.F_max [N]");
  EXPECT_EQ(header,
            "row,name,folder,status,exit_code,preset,particles.seed,loading.F_max,"
            "fixed.settlement_F_max_m,fixed.settlement_end_m,fixed.creep_hold_m,fixed.balance_rel,"
            "fixed.tile_force_cv,fixed.ev1_Pa,fixed.ev2_Pa,fixed.ev2_ev1,"
            "fixed.settlement_F_max_seated_m,fixed.porosity,"
            "viscoelastic.settlement_F_max_m,viscoelastic.settlement_end_m,"
            "viscoelastic.creep_hold_m,viscoelastic.balance_rel,viscoelastic.tile_force_cv,"
            "viscoelastic.ev1_Pa,viscoelastic.ev2_Pa,viscoelastic.ev2_ev1,"
            "viscoelastic.settlement_F_max_seated_m,viscoelastic.porosity,wall_s");
  EXPECT_EQ(row,
            "1,a,runs/a,ok,0,tiny,1,10000,0.005,0.006,1e-04,2e-05,1.5,,,,0.0025,0.395,0.009,0.01,"
            "2e-04,-1e-05,0.4,,,,0.0045,0.395,12.5");
}

TEST_F(SweepResults, EnsembleCsvHoldsTheStatisticsOfEachGroup) {
  const SweepTable t = parse(
      "preset particles.seed loading.F_max\n"
      "tiny 1 10000\ntiny 2 10000\ntiny 3 10000\ntiny 1 17715\n");
  std::vector<RowResult> results;
  const double f[] = {1.0, 2.0, 4.0, 1.0};
  for (size_t i = 0; i < t.rows.size(); ++i) {
    if (i != 2) finishedRow(rowFolder(dir, t.rows[i]), t.rows[i], f[i], false);
    results.push_back(readRowResult(rowFolder(dir, t.rows[i]), t.rows[i].cfg));
  }
  const std::string csv = ensembleCsv(t, results);
  EXPECT_NE(csv.find("\ngroup,n_runs,seeds,preset,loading.F_max,output,mean,sd,min,max\n"),
            std::string::npos)
      << csv;
  // Group 1: seeds 1 and 2 (row 3 is missing): 5 and 10 mm: mean 7.5, sd 5 / sqrt(2).
  EXPECT_NE(csv.find("\n1,2,1;2,tiny,10000,fixed.settlement_F_max_m,0.0075,0.0035355339059327377,"
                     "0.005,0.01\n"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find("\n2,1,1,tiny,17715,fixed.settlement_F_max_m,0.005,,0.005,0.005\n"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find("\n1,2,1;2,tiny,10000,fixed.ev1_Pa,,,,\n"), std::string::npos) << csv;
}

TEST(SweepCsv, NumbersRoundTripAndNaNIsEmpty) {
  EXPECT_EQ(csvNumber(0.1), "0.1");
  EXPECT_EQ(csvNumber(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(csvNumber(std::numeric_limits<double>::quiet_NaN()), "");
}

}  // namespace
}  // namespace subgrade::scenarios::sweep
