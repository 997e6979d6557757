// Sweep tables: both formats, the names, and one line per problem of a bad table.
#include "scenarios/sweep/sweep_table.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "sweep_test_support.hpp"

namespace subgrade::scenarios::sweep {
namespace {

using test::parse;

/// The problems a table is refused with (none: parsed).
std::vector<std::string> problemsOf(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e.problems();
  }
  return {};
}

TEST(SweepTable, WhitespaceAndCsvGiveTheSameRows) {
  const SweepTable ws = parse(
      "# a comment\n"
      "description preset particles.seed loading.F_max\n"
      "\n"
      "a tiny 1 10000\n"
      "b tiny 2 -\n");
  const SweepTable csv = parse(
      "description, preset, particles.seed, loading.F_max\n"
      "a, tiny, 1, 10000\r\n"
      "b,tiny,2,\n");
  ASSERT_EQ(ws.rows.size(), 2u);
  ASSERT_EQ(csv.rows.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(ws.rows[i].name, csv.rows[i].name);
    EXPECT_EQ(ws.rows[i].overrides, csv.rows[i].overrides);
    EXPECT_EQ(configFingerprint(ws.rows[i].cfg), configFingerprint(csv.rows[i].cfg));
  }
  EXPECT_EQ(ws.rows[0].row, 1);
  EXPECT_EQ(ws.rows[0].line, 4);
  EXPECT_EQ(ws.rows[0].cfg.seed, 1u);
  EXPECT_EQ(ws.rows[0].cfg.F_max, 10000.0);
  // '-' and an empty CSV field keep the preset's value.
  EXPECT_EQ(ws.rows[1].overrides, (std::vector<std::string>{"particles.seed=2"}));
  EXPECT_EQ(ws.keys(), (std::vector<std::string>{"particles.seed", "loading.F_max"}));
  EXPECT_EQ(plateLoadArguments(ws.rows[0]),
            (std::vector<std::string>{"--preset", "tiny", "--set", "particles.seed=1", "--set",
                                      "loading.F_max=10000"}));
}

TEST(SweepTable, RowsWithoutDescriptionAreNamedByAHashOfTheirSettings) {
  const SweepTable t = parse("preset particles.seed\ntiny 1\ntiny 2\n");
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0].name, hashedRowName(t.columns, t.rows[0].values, -1));
  EXPECT_NE(t.rows[0].name, t.rows[1].name);
  EXPECT_EQ(t.rows[0].name.size(), 9u);
  EXPECT_EQ(t.rows[0].name[0], 'r');
  // The description does not enter the hash; the order of the columns does.
  EXPECT_EQ(hashedRowName({"description", "a"}, {"x", "1"}, 0),
            hashedRowName({"description", "a"}, {"y", "1"}, 0));
  EXPECT_NE(hashedRowName({"a", "b"}, {"1", "2"}, -1), hashedRowName({"b", "a"}, {"2", "1"}, -1));
  // A fixed value: the folder names of existing sweeps must not move.
  EXPECT_EQ(hashedRowName({"particles.seed"}, {"1"}, -1), "rb9f0028f");
}

TEST(SweepTable, NoPresetColumnMeansThePlateLoadDefault) {
  const SweepTable t = parse("particles.seed\n3\n");
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.rows[0].preset, kDefaultPreset);
}

TEST(SweepTable, RowNamesMustBeFolderNames) {
  EXPECT_TRUE(isValidRowName("dense_yade_eta0.05"));
  EXPECT_TRUE(isValidRowName("k1+10"));
  EXPECT_FALSE(isValidRowName(""));
  EXPECT_FALSE(isValidRowName(".."));
  EXPECT_FALSE(isValidRowName("a/b"));
  EXPECT_FALSE(isValidRowName("logs"));
  EXPECT_FALSE(isValidRowName(std::string(101, 'a')));
}

TEST(SweepTable, EachProblemIsOneLineNamingTheLine) {
  auto one = [](const std::string& text, const std::string& part) {
    const auto p = problemsOf(text);
    ASSERT_EQ(p.size(), 1u) << text;
    EXPECT_NE(p[0].find(part), std::string::npos) << p[0];
  };
  one("preset particles.rmin\ntiny 0.02\n",
      "t.table:1: column 'particles.rmin' is not a configuration key (did you mean "
      "'particles.r_min'?)");
  one("preset particles.seed\ntiny 1 2\n", "t.table:2: 3 values for 2 columns");
  one("preset particles.r_min\ntiny nan\n", "t.table:2: particles.r_min [m] = nan is invalid");
  one("preset particles.seed\ntiny abc\n", "t.table:2: ");
  one("preset loading.protocol\ntiny astm\n", "allowed ramp, din18134 or cyclic");
  one("description preset\na tiny\na tiny\n",
      "t.table:3: description 'a' repeats line 2's: allowed a distinct description per row");
  one("preset particles.seed\ntiny 1\ntiny 1\n", "t.table:3: the same settings as line 2");
  one("preset particles.seed\n", "t.table has no rows");
  one("# only a comment\n", "t.table has no header");
  one("preset particles.seed\nnosuch 1\n", "preset 'nosuch' is unknown");
  one("preset particles.seed particles.seed\ntiny 1 2\n", "column 'particles.seed' appears twice");
  one("preset config\ntiny x.toml\n", "columns 'preset' and 'config' both given");
  one("description preset\na/b tiny\n", "description 'a/b' cannot name a folder");
  one("config\n/nonexistent/x.toml\n", "/nonexistent/x.toml");
  one("preset particles.seed\ntiny 1\"\n", "holds ',' or a quote");
}

TEST(SweepTable, EveryBadRowIsReported) {
  const auto p = problemsOf("preset particles.r_min\ntiny nan\ntiny 0.02\ntiny -1\ntiny\n");
  ASSERT_EQ(p.size(), 3u);
  EXPECT_NE(p[0].find("t.table:2:"), std::string::npos);
  EXPECT_NE(p[1].find("t.table:4:"), std::string::npos);
  EXPECT_NE(p[2].find("t.table:5:"), std::string::npos);
}

}  // namespace
}  // namespace subgrade::scenarios::sweep
