// findDataFile: the path as given first, then $SUBGRADE_DATA_DIR, the installed data folder, the
// source tree; an error naming every place searched when none holds the file.
#include "core/data_files.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include "core/error.hpp"

namespace fs = std::filesystem;
using namespace subgrade;

namespace {

/// A scratch folder (one per test: ctest runs the tests as parallel processes) with
/// $SUBGRADE_DATA_DIR unset, restored afterwards.
class DataFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    m_dir = fs::temp_directory_path() /
            ("subgrade_data_files_" + std::string(info->name()) + "_" + std::to_string(getpid()));
    fs::remove_all(m_dir);
    fs::create_directories(m_dir);
    if (const char* env = std::getenv("SUBGRADE_DATA_DIR")) m_saved_env = env;
    unsetenv("SUBGRADE_DATA_DIR");
    m_saved_cwd = fs::current_path();
  }
  void TearDown() override {
    fs::current_path(m_saved_cwd);
    if (m_saved_env.empty())
      unsetenv("SUBGRADE_DATA_DIR");
    else
      setenv("SUBGRADE_DATA_DIR", m_saved_env.c_str(), 1);
    fs::remove_all(m_dir);
  }
  /// Writes a small file at m_dir / rel and returns its path.
  fs::path write(const fs::path& rel) const {
    const fs::path p = m_dir / rel;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << "x\n";
    return p;
  }
  fs::path m_dir;
  std::string m_saved_env;
  fs::path m_saved_cwd;
};

/// The one problem of an InputError thrown by findDataFile(rel, what), or "" when none is.
std::string failure(const fs::path& rel, std::string_view what) {
  try {
    (void)findDataFile(rel, what);
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems().size(), 1u);
    return e.problems().front();
  }
  return {};
}

}  // namespace

TEST_F(DataFilesTest, AnExistingPathIsReturnedAsGiven) {
  const fs::path abs = write("given.toml");
  EXPECT_EQ(findDataFile(abs, "x"), abs);
  fs::current_path(m_dir);
  EXPECT_EQ(findDataFile("given.toml", "x"), fs::path("given.toml"));
  EXPECT_EQ(locateDataFile("given.toml", "x").origin, DataFileOrigin::AsGiven);
}

TEST_F(DataFilesTest, TheSourceTreeHoldsThePresetsOfABuild) {
  fs::current_path(m_dir);  // not the source tree
  const DataFile f = locateDataFile("assets/presets/tiny.toml", "--preset");
  EXPECT_EQ(f.path, fs::path(SUBGRADE_SOURCE_DIR).lexically_normal() / "assets/presets/tiny.toml");
  EXPECT_EQ(f.origin, DataFileOrigin::SourceTree);
  EXPECT_TRUE(fs::exists(findDataFile("assets/plate.obj", "plate.mesh")));
}

TEST_F(DataFilesTest, TheEnvironmentComesBeforeTheSourceTree) {
  fs::current_path(m_dir);
  const fs::path data = m_dir / "data";
  const fs::path mine = write("data/assets/presets/tiny.toml");
  setenv("SUBGRADE_DATA_DIR", data.c_str(), 1);
  const DataFile f = locateDataFile("assets/presets/tiny.toml", "--preset");
  EXPECT_EQ(f.path, mine);
  EXPECT_EQ(f.origin, DataFileOrigin::Environment);
  EXPECT_EQ(dataSearchDirs().front(), data);
  // A file only the source tree holds is still found there.
  EXPECT_EQ(locateDataFile("assets/plate.obj", "plate.mesh").origin, DataFileOrigin::SourceTree);
}

TEST_F(DataFilesTest, AMissingFileNamesWhatThePathAndEveryPlaceSearched) {
  fs::current_path(m_dir);
  setenv("SUBGRADE_DATA_DIR", (m_dir / "data").c_str(), 1);
  const std::string msg = failure("assets/presets/nosuch.toml", "--preset");
  EXPECT_NE(msg.find("--preset"), std::string::npos) << msg;
  EXPECT_NE(msg.find("assets/presets/nosuch.toml"), std::string::npos) << msg;
  EXPECT_NE(msg.find(m_dir.string()), std::string::npos) << msg;  // the working directory
  for (const fs::path& dir : dataSearchDirs())
    EXPECT_NE(msg.find(dir.string()), std::string::npos) << dir << " not in: " << msg;
  EXPECT_NE(msg.find(fs::path(SUBGRADE_SOURCE_DIR).lexically_normal().string()), std::string::npos)
      << msg;
  // An absolute path is not looked up elsewhere.
  const std::string abs = failure("/nonexistent/plate.obj", "plate.mesh");
  EXPECT_NE(abs.find("plate.mesh: /nonexistent/plate.obj does not exist"), std::string::npos)
      << abs;
  EXPECT_EQ(abs.find(SUBGRADE_SOURCE_DIR), std::string::npos) << abs;
}
