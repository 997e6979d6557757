// Array configuration keys (foundation.chain_*, loading.cyclic_peaks / cyclic_counts): read from
// TOML arrays and from --set text, written back as arrays, bad input reported per key; the
// cyclic schedule's 0.4.0 strings still read; the Kelvin-chain keys' validation and the per-tile
// parameters with bedding forms.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "config_test_support.hpp"
#include "core/error.hpp"
#include "scenarios/plate_load/config.hpp"

namespace {

namespace sc = subgrade::scenarios;
using sc::PlateLoadConfig;
using namespace subgrade::scenarios::test;

std::vector<std::string> validKelvin(const std::vector<std::string>& sets) {
  PlateLoadConfig c;
  std::vector<std::string> all = {"foundation.model=kelvin_chain"};
  all.insert(all.end(), sets.begin(), sets.end());
  sc::applyOverrides(c, all);
  return sc::validate(c);
}

}  // namespace

TEST(ConfigArrays, TomlArraysAndOverridesReadAndWriteBack) {
  const PlateLoadConfig c = sc::loadPlateLoadConfig(
      writeTemp("array_read",
                "[foundation]\nmodel = \"kelvin_chain\"\nchain_k = [1.0e4, 20000, 3e4]\n"
                "chain_c = [1e3, -1, 2.5]\n[loading]\ncyclic_peaks = [1e5, 2e5]\n"
                "cyclic_counts = [3, 4]\n"));
  EXPECT_EQ(c.chain_k, (std::vector<double>{1e4, 2e4, 3e4}));
  EXPECT_EQ(c.chain_c, (std::vector<double>{1e3, -1.0, 2.5}));
  EXPECT_EQ(c.cyclic_counts, (std::vector<double>{3, 4}));
  const std::string toml = sc::toToml(c);
  EXPECT_NE(toml.find("chain_k = [10000.0, 20000.0, 30000.0]"), std::string::npos) << toml;
  EXPECT_NE(toml.find("cyclic_peaks = [1e5, 2e5]"), std::string::npos) << toml;
  // Written and read back: the same configuration.
  const PlateLoadConfig back = sc::loadPlateLoadConfig(writeTemp("array_back", toml));
  EXPECT_EQ(back.chain_c, c.chain_c);
  EXPECT_EQ(sc::configFingerprint(back), sc::configFingerprint(c));

  PlateLoadConfig o;
  sc::applyOverrides(o, {"foundation.chain_k=[1e4,2e4]", "foundation.chain_c= [ 1, 2 ] ",
                         "loading.cyclic_peaks=1e5, 2e5"});
  EXPECT_EQ(o.chain_k, (std::vector<double>{1e4, 2e4}));
  EXPECT_EQ(o.chain_c, (std::vector<double>{1, 2}));
  EXPECT_EQ(o.cyclic_peaks, (std::vector<double>{1e5, 2e5}));
}

TEST(ConfigArrays, TheCyclicStringsOfOldFilesStillRead) {
  const PlateLoadConfig c = sc::loadPlateLoadConfig(writeTemp(
      "array_legacy", "[loading]\ncyclic_peaks = \"1e5, 1.5e5\"\ncyclic_counts = \"\"\n"));
  EXPECT_EQ(c.cyclic_peaks, (std::vector<double>{1e5, 1.5e5}));
  EXPECT_TRUE(c.cyclic_counts.empty());
  // An empty schedule hashes as the 0.4.0 string did, so old run folders keep their fingerprint.
  EXPECT_EQ(sc::configFingerprint(PlateLoadConfig{}),
            sc::configFingerprint(sc::loadPlateLoadConfig(writeTemp(
                "array_legacy2", "[loading]\ncyclic_peaks = \"\"\ncyclic_counts = \"\"\n"))));
}

TEST(ConfigArrays, BadArraysGetOneLineNamingTheKey) {
  const auto p = loadProblems("array_bad",
                              "[foundation]\nchain_k = \"1e4\"\nchain_c = [1, \"x\"]\n"
                              "chain_kb = [nan]\nchain_cb = [[1]]\n");
  ASSERT_EQ(p.size(), 4u) << joined(p);
  EXPECT_TRUE(anyContains(p, "foundation.chain_k [N/m] = \"1e4\" in ")) << joined(p);
  EXPECT_TRUE(anyContains(p, "has the wrong type (string): expected an array of numbers"));
  EXPECT_TRUE(anyContains(p, "foundation.chain_c [N s/m] = [1, \"x\"] in ")) << joined(p);
  EXPECT_TRUE(anyContains(p, "foundation.chain_kb [N/m^3] = [nan] in ")) << joined(p);
  EXPECT_TRUE(anyContains(p, "has a nan element"));
  EXPECT_TRUE(anyContains(p, "element of the wrong type (array)"));
  PlateLoadConfig c;
  for (const char* bad : {"foundation.chain_k=[1e4", "foundation.chain_k=[1,,x]",
                          "foundation.chain_k=[nan]", "loading.cyclic_counts=1 two"}) {
    try {
      sc::applyOverrides(c, {bad});
      ADD_FAILURE() << bad << " accepted";
    } catch (const subgrade::InputError& e) {
      ASSERT_EQ(e.problems().size(), 1u);
      EXPECT_NE(e.problems()[0].find("as an array of numbers"), std::string::npos)
          << e.problems()[0];
    }
  }
}

TEST(ConfigArrays, KelvinChainKeysAreValidated) {
  EXPECT_TRUE(validKelvin({}).empty());
  EXPECT_TRUE(
      validKelvin({"foundation.chain_k=[1e4,2e4,3e4]", "foundation.chain_c=[1e3,1e4,-1]"}).empty());
  struct Case {
    std::vector<std::string> sets;
    std::string expect;
  };
  const Case cases[] = {
      {{"foundation.chain_k=[]"},
       "foundation.chain_k [N/m] = [] is invalid: allowed an array of 1 to 8 numbers"},
      {{"foundation.chain_k=[1e4,2e4]"}, "as many numbers as foundation.chain_k (2, not 1)"},
      {{"foundation.chain_k=[-5]"}, "foundation.chain_k [N/m] = [-5.0] is invalid"},
      {{"foundation.chain_c=[0]"}, "foundation.chain_c [N s/m] = [0.0] is invalid"},
      {{"foundation.chain_k0=inf"}, "foundation.chain_k0 [N/m] = inf is invalid: allowed finite"},
      {{"foundation.chain_c0=0"}, "foundation.chain_c0 [N s/m] = 0 is invalid"},
      {{"foundation.rotational=true"}, "foundation.rotational [-] = true is invalid"},
      {{"foundation.chain_c=[1e-12]"}, "time scale"},
      {{"foundation.chain_k=[1e4]", "foundation.chain_kb=[1e7]"}, "are both given"},
  };
  for (const Case& k : cases) {
    const auto p = validKelvin(k.sets);
    EXPECT_EQ(p.size(), 1u) << k.expect << ":\n" << joined(p);
    EXPECT_TRUE(anyContains(p, k.expect)) << k.expect << ":\n" << joined(p);
  }
  // A model not allowed is refused where it is read (config_choices_test).
}

TEST(ConfigArrays, BeddingFormsGiveThePerTileChain) {
  PlateLoadConfig c;  // tiles 0.025 m square: area 6.25e-4 m^2
  sc::applyOverrides(c, {"foundation.model=kelvin_chain", "foundation.chain_kb0=2e7",
                         "foundation.chain_kb=[1e7, 4e7]", "foundation.chain_c=[1e4, 2e4]"});
  EXPECT_TRUE(sc::validate(c).empty()) << joined(sc::validate(c));
  const auto p = sc::tileChainParams(c);
  const double a = sc::tileTopArea(c);
  EXPECT_EQ(p.k0, 2e7 * a);
  EXPECT_EQ(p.c0, -1.0);
  ASSERT_EQ(p.n, 2);
  EXPECT_EQ(p.k[0], 1e7 * a);
  EXPECT_EQ(p.k[1], 4e7 * a);
  EXPECT_EQ(p.c[1], 2e4);
  // A later per-tile array replaces the earlier bedding form, as k1 does kb1.
  sc::applyOverrides(c, {"foundation.chain_k=[1e3, 2e3]"});
  EXPECT_TRUE(c.chain_kb.empty());
  EXPECT_EQ(sc::tileChainParams(c).k[1], 2e3);
  // The model's keys at their defaults leave the fingerprint of the paper's configuration alone.
  PlateLoadConfig d;
  sc::applyOverrides(d, {"foundation.chain_k=[6250]"});
  EXPECT_EQ(sc::configFingerprint(d), sc::configFingerprint(PlateLoadConfig{}));
}
