// The config choices parsed once into enums, the machine-dependent pre-run check, and the reset
// of sections by value.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <span>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "config_test_support.hpp"
#include "core/error.hpp"
#include "scenarios/plate_load/config.hpp"

namespace {

namespace fs = std::filesystem;
namespace sc = subgrade::scenarios;
using sc::PlateLoadConfig;
using subgrade::InputError;

using namespace subgrade::scenarios::test;

}  // namespace

TEST(PlateLoadConfig, HostProblemsCompareTheParticleCountWithThisMachine) {
  // 1.5e8 particles of r = 1 mm in a 1 m box, 1 m deep: within the 32-bit ids (validate() is
  // machine-independent and accepts it), beyond any machine's memory at 8 kB each (1.2 TB).
  PlateLoadConfig c;
  c.r_min = c.r_max = 0.001;
  c.layer_thickness = 1.0;
  EXPECT_TRUE(sc::validate(c).empty()) << joined(sc::validate(c));
  const auto host = sc::hostProblems(c);
  ASSERT_EQ(host.size(), 1u) << joined(host);
  EXPECT_TRUE(anyContains(host, "gives about 1.48e+08 particles: allowed at most")) << joined(host);
  EXPECT_TRUE(anyContains(host, "GB of memory at ~18 kB per particle")) << joined(host);
  c.scenario_jobs = 1;
  EXPECT_TRUE(anyContains(sc::hostProblems(c), "GB of memory at ~8 kB per particle"));
  // Beyond the ids validate() reports the count, hostProblems() does not repeat it.
  c.box_size = 10.0;
  c.layer_thickness = 10.0;
  EXPECT_TRUE(anyContains(
      sc::validate(c), "particles: allowed at most 1e+09 (32-bit body ids and broadphase handles)"))
      << joined(sc::validate(c));
  EXPECT_TRUE(sc::hostProblems(c).empty()) << joined(sc::hostProblems(c));
  // The paper's 55,000 particles fit, and an invalid count is validate()'s to report.
  EXPECT_TRUE(sc::hostProblems(PlateLoadConfig{}).empty());
  c = PlateLoadConfig{};
  c.r_min = -1.0;
  EXPECT_TRUE(sc::hostProblems(c).empty());
}

TEST(PlateLoadConfig, ChoicesAreParsedWhereTheyAreRead) {
  PlateLoadConfig c;
  sc::applyOverride(c, "loading.protocol=din18134");
  sc::applyOverride(c, "plate.dofs=vertical");
  sc::applyOverride(c, "materials.face_radius=yade");
  sc::applyOverride(c, "materials.rolling_model=epsd2");
  sc::applyOverride(c, "particles.settle_until=rest");
  sc::applyOverride(c, "foundation.model=kelvin_chain");
  EXPECT_EQ(c.settle_until, sc::SettleUntil::Rest);
  EXPECT_EQ(c.foundation_model, sc::FoundationModel::KelvinChain);
  EXPECT_EQ(c.protocol, sc::LoadingProtocol::Din18134);
  EXPECT_EQ(c.plate_dofs, sc::PlateDofs::Vertical);
  EXPECT_EQ(c.face_radius, sc::FaceRadius::Yade);
  EXPECT_EQ(c.rolling_model, subgrade::rheology::RollingModel::Epsd2);
  // The TOML text names them as before, and reads back.
  const std::string text = sc::toToml(c);
  EXPECT_NE(text.find("protocol = \"din18134\""), std::string::npos) << text;
  EXPECT_NE(text.find("dofs = \"vertical\""), std::string::npos) << text;
  EXPECT_NE(text.find("face_radius = \"yade\""), std::string::npos) << text;
  EXPECT_NE(text.find("rolling_model = \"epsd2\""), std::string::npos) << text;
  EXPECT_NE(text.find("settle_until = \"rest\""), std::string::npos) << text;
  EXPECT_NE(text.find("model = \"kelvin_chain\""), std::string::npos) << text;
  EXPECT_EQ(sc::toToml(sc::loadPlateLoadConfig(writeTemp("choices", text))), text);
  for (const auto d : {sc::PlateDofs::Guided, sc::PlateDofs::Free, sc::PlateDofs::Vertical})
    EXPECT_EQ(sc::parsePlateDofs(sc::plateDofsName(d)), d);
  EXPECT_EQ(sc::parseLoadingProtocol("ramp"), sc::LoadingProtocol::Ramp);
  EXPECT_EQ(sc::parseFaceRadius("hertz"), sc::FaceRadius::Hertz);
  EXPECT_FALSE(sc::parseFaceRadius("Yade").has_value());

  // A name not allowed: one line naming the value and what is allowed; c unchanged.
  const std::pair<const char*, const char*> bad[] = {
      {"loading.protocol=astm",
       "loading.protocol [-] = \"astm\" is invalid: allowed ramp, din18134 or cyclic"},
      {"plate.dofs=tilt", "plate.dofs [-] = \"tilt\" is invalid: allowed guided, free or vertical"},
      {"materials.face_radius=Yade",
       "materials.face_radius [-] = \"Yade\" is invalid: allowed hertz or yade"},
      {"materials.rolling_model=yadee",
       "materials.rolling_model [-] = \"yadee\" is invalid: allowed yade, epsd2 or none"},
      {"particles.settle_until=soon",
       "particles.settle_until [-] = \"soon\" is invalid: allowed time or rest"},
      {"foundation.model=kelvn",
       "foundation.model [-] = \"kelvn\" is invalid: allowed burgers or kelvin_chain"},
  };
  for (const auto& [assignment, expected] : bad) {
    PlateLoadConfig d = c;
    try {
      sc::applyOverride(d, assignment);
      ADD_FAILURE() << assignment << " was accepted";
    } catch (const InputError& e) {
      ASSERT_EQ(e.problems().size(), 1u) << joined(e.problems());
      EXPECT_EQ(e.problems().front(), expected);
    }
    EXPECT_EQ(sc::toToml(d), text) << assignment;
  }
  const auto problems =
      loadProblems("bad_choices", "[loading]\nprotocol = \"astm\"\n[plate]\ndofs = 3\n");
  ASSERT_EQ(problems.size(), 2u) << joined(problems);
  EXPECT_TRUE(anyContains(problems, "loading.protocol [-] = \"astm\" in ")) << joined(problems);
  EXPECT_TRUE(anyContains(problems, ":2:1 is invalid: allowed ramp, din18134 or cyclic"))
      << joined(problems);
  EXPECT_TRUE(anyContains(problems, "plate.dofs [-] = 3 in ")) << joined(problems);
  EXPECT_TRUE(anyContains(problems, "has the wrong type (integer): expected a string"))
      << joined(problems);
}

namespace {
// The reset as the driver did it before withSectionsReset: each default's text through --set.
PlateLoadConfig resetByText(const PlateLoadConfig& c, std::span<const std::string_view> sections) {
  PlateLoadConfig t = c;
  for (const sc::ConfigKeyInfo& k : sc::configKeys()) {
    const bool listed = std::any_of(sections.begin(), sections.end(), [&k](std::string_view s) {
      return k.key.size() > s.size() && k.key.compare(0, s.size(), s) == 0 &&
             k.key[s.size()] == '.';
    });
    if (!listed) continue;
    std::string v = k.default_value;
    if (v.size() >= 2 && v.front() == '"' && v.back() == '"')
      v = v.substr(1, v.size() - 2);  // a TOML string
    sc::applyOverride(t, k.key + "=" + v);
  }
  return t;
}
}  // namespace

TEST(PlateLoadConfig, WithSectionsResetEqualsTheTextRouteForEveryKey) {
  // Every key away from its default: "3" for numbers and paths, another name for the choices.
  PlateLoadConfig c;
  for (const sc::ConfigKeyInfo& k : sc::configKeys()) {
    const std::string other = k.key == "loading.protocol"          ? "din18134"
                              : k.key == "plate.dofs"              ? "free"
                              : k.key == "materials.face_radius"   ? "yade"
                              : k.key == "materials.rolling_model" ? "none"
                              : k.key == "particles.settle_until"  ? "rest"
                              : k.key == "foundation.model"        ? "kelvin_chain"
                              : k.key == "foundation.rotational"   ? "true"
                                                                   : "3";
    sc::applyOverride(c, k.key + "=" + other);
  }
  const std::vector<std::string> changed = [&c] {
    std::vector<std::string> keys;
    const std::string all_default = sc::toToml(PlateLoadConfig{}), here = sc::toToml(c);
    std::istringstream a(all_default), b(here);
    std::string la, lb;
    while (std::getline(a, la) && std::getline(b, lb))
      if (la != lb) keys.push_back(lb);
    return keys;
  }();
  // Every key printed by toToml (loading.sigma_max is an input only, resolved into F_max).
  const auto keys = sc::configKeys();
  const auto printed =
      std::count_if(keys.begin(), keys.end(), [](const sc::ConfigKeyInfo& k) { return k.printed; });
  EXPECT_EQ(changed.size(), static_cast<std::size_t>(printed)) << joined(changed);

  std::vector<std::string> sections;
  for (const sc::ConfigKeyInfo& k : sc::configKeys()) {
    const std::string s = k.key.substr(0, k.key.rfind('.'));
    if (std::find(sections.begin(), sections.end(), s) == sections.end()) sections.push_back(s);
  }
  sections.push_back("materials");  // a parent section covers its sub-tables
  for (const std::string& s : sections) {
    const std::string_view one[] = {s};
    EXPECT_EQ(sc::toToml(sc::withSectionsReset(c, one)), sc::toToml(resetByText(c, one))) << s;
  }
  // The driver's two lists, and every section at once.
  const std::string_view not_specimen[] = {"loading", "foundation", "output"};
  EXPECT_EQ(sc::toToml(sc::withSectionsReset(c, not_specimen)),
            sc::toToml(resetByText(c, not_specimen)));
  std::vector<std::string_view> all(sections.begin(), sections.end());
  EXPECT_EQ(sc::toToml(sc::withSectionsReset(c, all)), sc::toToml(PlateLoadConfig{}));
  EXPECT_EQ(sc::configFingerprint(sc::withSectionsReset(c, all)),
            sc::configFingerprint(PlateLoadConfig{}));
  // Nothing listed: nothing changes; a section name is not a prefix of another's keys.
  EXPECT_EQ(sc::toToml(sc::withSectionsReset(c, {})), sc::toToml(c));
  const std::string_view partial[] = {"mat"};
  EXPECT_EQ(sc::toToml(sc::withSectionsReset(c, partial)), sc::toToml(c));
}
