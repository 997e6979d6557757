// The one numeric CSV reader (soft-contact results, plate-load time series, tiles, particles).
#include "io/csv_reader.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace subgrade;

namespace {

fs::path writeCsv(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() /
                     ("subgrade_csv_" + name + "_" + std::to_string(::getpid()) + ".csv");
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

std::string joined(const Problems& pr) {
  std::string s;
  for (const auto& p : pr.items()) s += p + "\n";
  return s;
}

}  // namespace

TEST(CsvReader, ReadsColumnsByNameInAnyOrderWithSpacesAndCrLf) {
  const fs::path f = writeCsv("order", "b, a ,unused\r\n2.5,1e-3,x\r\n\r\n-4,+7,y\r\n");
  Problems pr;
  auto cols = io::readNumericCsv(f, {"a", "b"}, pr);
  ASSERT_TRUE(pr.empty()) << joined(pr);
  EXPECT_EQ(cols["a"], (std::vector<double>{1e-3, 7.0}));
  EXPECT_EQ(cols["b"], (std::vector<double>{2.5, -4.0}));
}

TEST(CsvReader, ReportsEveryBadRowWithLineAndColumn) {
  // The plate-load resume used a reader of its own that took columns by position, ignored extra
  // fields and stopped at the first bad one; now every problem names its line and column.
  const fs::path f = writeCsv("bad", "t,F\n0,1\n0.1,2,3\n0.2,abc\n0.3,1e999\n0.4,nan\n");
  Problems pr;
  io::readNumericCsv(f, {"t", "F"}, pr);
  const std::string all = joined(pr);
  EXPECT_EQ(pr.items().size(), 4u) << all;
  EXPECT_NE(all.find("line 3 has 3 fields, the header has 2"), std::string::npos) << all;
  EXPECT_NE(all.find("line 4, column 'F': 'abc' is not a finite number"), std::string::npos) << all;
  EXPECT_NE(all.find("line 5, column 'F': '1e999'"), std::string::npos) << all;
  EXPECT_NE(all.find("line 6, column 'F': 'nan'"), std::string::npos) << all;
}

TEST(CsvReader, NonFiniteAndEmptyTablesOnlyWhenAllowed) {
  const fs::path f = writeCsv("nan", "t,F\n0,nan\n1,-inf\n2,-nan\n");
  Problems pr;
  auto cols = io::readNumericCsv(f, {"t", "F"}, pr, {.allow_non_finite = true});
  ASSERT_TRUE(pr.empty()) << joined(pr);
  EXPECT_TRUE(std::isnan(cols["F"][0]));
  EXPECT_EQ(cols["F"][1], -INFINITY);
  EXPECT_TRUE(std::isnan(cols["F"][2]) && std::signbit(cols["F"][2]));  // the sign survives
  const fs::path e = writeCsv("empty", "t,F\n");
  Problems none, some;
  io::readNumericCsv(e, {"t", "F"}, none, {.allow_empty = true});
  EXPECT_TRUE(none.empty()) << joined(none);
  io::readNumericCsv(e, {"t", "F"}, some);
  EXPECT_NE(joined(some).find("no data rows"), std::string::npos);
  Problems missing;
  io::readNumericCsv(e, {"t", "G"}, missing);
  EXPECT_NE(joined(missing).find("missing column 'G'"), std::string::npos);
}
