// Inputs that were accepted and wrong: bedding moduli in the paper's printed unit, a per-tile
// value given with its bedding modulus, a stress typed into loading.F_max (and its alternative
// loading.sigma_max).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "config_test_support.hpp"
#include "scenarios/plate_load/config.hpp"

namespace {

using namespace subgrade::scenarios::test;
using sc::PlateLoadConfig;

// The problems validate() finds in the defaults with these overrides (one source).
std::vector<std::string> problemsWith(const std::vector<std::string>& overrides) {
  PlateLoadConfig c;
  sc::applyOverrides(c, overrides);
  return sc::validate(c);
}

}  // namespace

TEST(PlateLoadConfigTraps, BeddingModulusInThePapersPrintedUnitIsRefusedNamingMNPerM3) {
  const auto p = problemsWith({"foundation.kb1=20"});
  ASSERT_EQ(p.size(), 1u) << joined(p);
  EXPECT_NE(p[0].find("foundation.kb1 [N/m^3] = 20 is invalid: allowed >= 1e4"), std::string::npos)
      << p[0];
  EXPECT_NE(p[0].find("MN/m^3"), std::string::npos) << p[0];
  EXPECT_NE(p[0].find("kb1 = 20, kb2 = 10 N/m^3"), std::string::npos) << p[0];
  EXPECT_NE(p[0].find("write kb1 = 2e+07 for 20 MN/m^3"), std::string::npos) << p[0];
  const auto p2 = problemsWith({"foundation.kb2=10"});
  ASSERT_EQ(p2.size(), 1u) << joined(p2);
  EXPECT_NE(p2[0].find("foundation.kb2 [N/m^3] = 10 is invalid"), std::string::npos) << p2[0];
  // The implied values pass, a dashpot modulus has no floor, and unset stays unset.
  EXPECT_TRUE(
      problemsWith({"foundation.kb1=2e7", "foundation.kb2=1e7", "foundation.cb2=10"}).empty());
  EXPECT_TRUE(problemsWith({"foundation.kb1=nan"}).empty());
  EXPECT_EQ(problemsWith({"foundation.kb1=-1"}).size(), 1u);  // the old message, not a second
}

TEST(PlateLoadConfigTraps, PerTileValueAndItsBeddingModulusInOneSourceAreRefused) {
  const auto p = problemsWith({"foundation.k1=12500", "foundation.kb1=2e7"});
  ASSERT_EQ(p.size(), 1u) << joined(p);
  EXPECT_NE(p[0].find("foundation.k1 [N/m] = 12500 and foundation.kb1 [N/m^3] = 2e+07 are "
                      "both given: allowed one of them"),
            std::string::npos)
      << p[0];
  for (const auto& [a, b] :
       {std::pair<const char*, const char*>{"foundation.c1=5", "foundation.cb1=1e6"},
        {"foundation.k2=6250", "foundation.kb2=1e7"},
        {"foundation.c2=12500", "foundation.cb2=2e7"}}) {
    const auto q = problemsWith({a, b});
    EXPECT_TRUE(anyContains(q, "are both given")) << a << " " << b << ": " << joined(q);
  }
  // In one file too; the presets' "kb1 = nan" beside k1 is not a bedding modulus given.
  PlateLoadConfig f =
      sc::loadPlateLoadConfig(writeTemp("traps_both", "[foundation]\nk2 = 6250.0\nkb2 = 1e7\n"));
  EXPECT_TRUE(anyContains(sc::validate(f), "foundation.k2 [N/m] = 6250 and foundation.kb2"));
  PlateLoadConfig g =
      sc::loadPlateLoadConfig(writeTemp("traps_nan", "[foundation]\nk1 = 12500.0\nkb1 = nan\n"));
  EXPECT_TRUE(sc::validate(g).empty()) << joined(sc::validate(g));
}

TEST(PlateLoadConfigTraps, LaterSourceReplacesTheOtherKeyOfAPairAndTheDefaultsAreNotGiven) {
  // The per-tile defaults are never "given": a bedding modulus alone is fine.
  EXPECT_TRUE(problemsWith({"foundation.kb1=2e7"}).empty());
  // A file's k1 (the paper preset writes it), then --set kb1: the bedding modulus takes over.
  PlateLoadConfig c =
      sc::loadPlateLoadConfig(writeTemp("traps_layers", "[foundation]\nk1 = 12500.0\n"));
  sc::applyOverrides(c, {"foundation.kb1=3e7"});
  EXPECT_TRUE(sc::validate(c).empty()) << joined(sc::validate(c));
  EXPECT_EQ(sc::tileBurgersParams(c).k1, 3e7 * sc::tileTopArea(c));
  // Then --set k1: the per-tile value takes over, the modulus is unset again.
  sc::applyOverrides(c, {"foundation.k1=9000"});
  EXPECT_TRUE(std::isnan(c.kb1));
  EXPECT_EQ(sc::tileBurgersParams(c).k1, 9000.0);
  EXPECT_TRUE(sc::validate(c).empty()) << joined(sc::validate(c));
}

TEST(PlateLoadConfigTraps, StressTypedIntoFMaxIsRefusedNamingSigmaMax) {
  const auto p = problemsWith({"loading.F_max=250000000"});
  ASSERT_EQ(p.size(), 1u) << joined(p);
  EXPECT_NE(p[0].find("loading.F_max [N] = 2.5e+08 is invalid: allowed at most 989602 "),
            std::string::npos)
      << p[0];
  EXPECT_NE(p[0].find("loading.sigma_max [Pa] = 2.5e+08"), std::string::npos) << p[0];
  EXPECT_TRUE(problemsWith({"loading.F_max=1e5"}).empty());  // 1.4 MPa: a hard test, allowed
}

TEST(PlateLoadConfigTraps, SigmaMaxSetsFMaxFromThePlateAndLeavesTheTextAlone) {
  PlateLoadConfig c;
  sc::applyOverrides(c, {"loading.sigma_max=250000"});
  const double area = std::numbers::pi * (0.5 * 0.3) * (0.5 * 0.3);
  EXPECT_EQ(c.F_max, 250000.0 * area);
  EXPECT_TRUE(sc::validate(c).empty()) << joined(sc::validate(c));
  // The text and fingerprint are those of the F_max it gives; sigma_max is not printed.
  PlateLoadConfig same;
  same.F_max = c.F_max;
  EXPECT_EQ(sc::toToml(c), sc::toToml(same));
  EXPECT_EQ(sc::configFingerprint(c), sc::configFingerprint(same));
  EXPECT_EQ(sc::toToml(c).find("sigma_max = "), sc::toToml(c).find("din_sigma_max = ") + 4);
  // A later diameter moves F_max with it: the stress is what was given.
  sc::applyOverrides(c, {"plate.diameter=0.6"});
  EXPECT_EQ(c.F_max, 250000.0 * (std::numbers::pi * 0.3 * 0.3));
  // The defaults' text is unchanged by the key: every preset's config.toml stays the same.
  EXPECT_EQ(sc::toToml(PlateLoadConfig{}).find("sigma_max = nan"), std::string::npos);
  // It is listed with its unit and default like the others.
  bool listed = false;
  for (const auto& k : sc::configKeys()) {
    if (k.key != "loading.sigma_max") continue;
    listed = true;
    EXPECT_EQ(k.unit, "[Pa]");
    EXPECT_EQ(k.default_value, "nan");
    EXPECT_FALSE(k.printed);
  }
  EXPECT_TRUE(listed);
}

TEST(PlateLoadConfigTraps, FMaxAndSigmaMaxInOneSourceAreRefused) {
  const auto p = problemsWith({"loading.F_max=17715", "loading.sigma_max=250000"});
  ASSERT_EQ(p.size(), 1u) << joined(p);
  EXPECT_NE(p[0].find("loading.F_max [N] = "), std::string::npos) << p[0];
  EXPECT_NE(p[0].find("loading.sigma_max [Pa] = 250000 are both given"), std::string::npos) << p[0];
  // A preset's F_max, then --set sigma_max: the stress takes over.
  PlateLoadConfig c =
      sc::loadPlateLoadConfig(writeTemp("traps_fmax", "[loading]\nF_max = 17715.0\n"));
  sc::applyOverrides(c, {"loading.sigma_max=1e5"});
  EXPECT_TRUE(sc::validate(c).empty()) << joined(sc::validate(c));
  EXPECT_EQ(c.F_max, 1e5 * (std::numbers::pi * 0.15 * 0.15));
  // Then --set F_max: the force takes over, sigma_max is unset again.
  sc::applyOverrides(c, {"loading.F_max=5000"});
  EXPECT_TRUE(std::isnan(c.sigma_max));
  EXPECT_EQ(c.F_max, 5000.0);
  // Under din18134 sigma_max has no meaning: its top stress is din_sigma_max.
  EXPECT_TRUE(anyContains(problemsWith({"loading.protocol=din18134", "loading.sigma_max=1e5"}),
                          "loading.sigma_max [Pa] = 1e+05 is invalid: allowed nan (unset)"));
}

TEST(PlateLoadConfigTraps, WrittenConfigReadsBackAsTheSameRunWhenABeddingModulusIsSet) {
  // A run's config.toml must load, validate and fingerprint as the run did (--config of it, the
  // output-folder check, the sweep's re-reads): a bedding modulus set leaves its per-tile value
  // out of the text, whatever the earlier source gave it.
  PlateLoadConfig c =
      sc::loadPlateLoadConfig(writeTemp("traps_reload_base", "[foundation]\nk1 = 5000.0\n"));
  sc::applyOverrides(c, {"foundation.kb1=2e7", "foundation.cb2=3e7", "loading.sigma_max=2e5"});
  ASSERT_TRUE(sc::validate(c).empty()) << joined(sc::validate(c));
  const std::string text = sc::toToml(c);
  EXPECT_NE(text.find("# k1 not written: kb1 gives it"), std::string::npos) << text;
  EXPECT_NE(text.find("# c2 not written: cb2 gives it"), std::string::npos) << text;
  EXPECT_NE(text.find("\nk2 = 6250"), std::string::npos) << text;  // its modulus is unset
  const PlateLoadConfig back = sc::loadPlateLoadConfig(writeTemp("traps_reload", text));
  EXPECT_TRUE(sc::validate(back).empty()) << joined(sc::validate(back));
  EXPECT_EQ(sc::configFingerprint(back), sc::configFingerprint(c));
  EXPECT_EQ(sc::toToml(back), text);
  const subgrade::rheology::BurgersParams a = sc::tileBurgersParams(c),
                                          b = sc::tileBurgersParams(back);
  EXPECT_EQ(a.k1, b.k1);
  EXPECT_EQ(a.c1, b.c1);
  EXPECT_EQ(a.k2, b.k2);
  EXPECT_EQ(a.c2, b.c2);
  EXPECT_EQ(back.F_max, c.F_max);
  // The unused per-tile value does not enter the fingerprint: the defaults' k1 gives the same.
  PlateLoadConfig d;
  sc::applyOverrides(d, {"foundation.kb1=2e7", "foundation.cb2=3e7", "loading.sigma_max=2e5"});
  EXPECT_EQ(sc::configFingerprint(d), sc::configFingerprint(c));
  // A written file of the version before, with both keys of a pair, is refused, not misread.
  PlateLoadConfig old = sc::loadPlateLoadConfig(
      writeTemp("traps_reload_old", "[foundation]\nk1 = 12500.0\nkb1 = 2e7\n"));
  EXPECT_TRUE(anyContains(sc::validate(old), "are both given"));
}
