#pragma once
/// The table of configuration keys, shared by the files of the config (config.cpp: loading,
/// overrides, TOML text; config_validate.cpp: units in messages; config_choices.cpp: the choices'
/// names and their accessors): one row per key, the single
/// source of truth for loading, overrides, listing, validation messages (units), resetting
/// sections and the fingerprint (of the printed keys). Internal to scenarios/plate_load.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "scenarios/plate_load/config.hpp"

namespace subgrade::scenarios::detail {

/// A material's double: the material member, then its field.
using MaterialField = std::pair<MaterialConfig PlateLoadConfig::*, double MaterialConfig::*>;
/// The member a key binds.
using FieldPtr =
    std::variant<double PlateLoadConfig::*, int PlateLoadConfig::*,
                 std::uint64_t PlateLoadConfig::*, std::string PlateLoadConfig::*, MaterialField,
                 LoadingProtocol PlateLoadConfig::*, PlateDofs PlateLoadConfig::*,
                 FaceRadius PlateLoadConfig::*, rheology::RollingModel PlateLoadConfig::*,
                 SettleUntil PlateLoadConfig::*, FoundationModel PlateLoadConfig::*,
                 bool PlateLoadConfig::*, std::vector<double> PlateLoadConfig::*>;

/// One configuration key.
struct Binding {
  std::string key;          ///< "section.name"
  std::string unit;         ///< "[m]"
  std::string description;  ///< one line
  FieldPtr field;           ///< the member it sets
  /// Written by toToml() and fed to configFingerprint(); false for an input that each source
  /// resolves into another key (loading.sigma_max into F_max)
  bool printed = true;
};

/// Two keys that exclude each other within one source (config.hpp's head): `direct` always has
/// a value (a default), `alternative` is NaN when unset and replaces it when set.
struct ExclusivePair {
  const char* direct;       ///< "foundation.k1", "loading.F_max"
  const char* alternative;  ///< "foundation.kb1", "loading.sigma_max"
};

/// Every pair of keys that exclude each other.
inline constexpr ExclusivePair kExclusivePairs[] = {{"foundation.k1", "foundation.kb1"},
                                                    {"foundation.c1", "foundation.cb1"},
                                                    {"foundation.k2", "foundation.kb2"},
                                                    {"foundation.c2", "foundation.cb2"},
                                                    {"loading.F_max", "loading.sigma_max"},
                                                    {"foundation.chain_k0", "foundation.chain_kb0"},
                                                    {"foundation.chain_c0", "foundation.chain_cb0"},
                                                    {"foundation.chain_k", "foundation.chain_kb"},
                                                    {"foundation.chain_c", "foundation.chain_cb"}};

/// How a key's value is written: Choice is one of a few names (a TOML string), parsed to an enum;
/// Bool a TOML boolean (true or false); DoubleArray a TOML array of numbers ([1.0e4, 2.0e4]).
enum class FieldKind { Double, Int, UInt64, String, Choice, Bool, DoubleArray };

FieldKind kindOf(const Binding& b);                              ///< the kind of the bound member
double* doubleRef(const Binding& b, PlateLoadConfig& c);         ///< Double keys only
double doubleValue(const Binding& b, const PlateLoadConfig& c);  ///< Double keys only

/// DoubleArray keys only: the bound vector [unit of the key].
std::vector<double>* arrayRef(const Binding& b, PlateLoadConfig& c);
const std::vector<double>& arrayValue(const Binding& b, const PlateLoadConfig& c);
/// Whether the alternative of an exclusive pair is unset: a NaN double or an empty array.
bool isUnset(const Binding& b, const PlateLoadConfig& c);
/// Unsets the alternative of an exclusive pair (NaN or empty).
void unset(const Binding& b, PlateLoadConfig& c);
/// Parses "[1e4, 2e4]" (brackets optional, commas and/or blanks between the numbers); nullopt
/// with the reason in `why` for a non-number, NaN or an unclosed bracket.
std::optional<std::vector<double>> parseNumberList(std::string_view text, std::string& why);
/// An array of doubles in TOML syntax: "[1.0e4, 2.0e4]".
std::string tomlArray(const std::vector<double>& v);

/// The name of a Choice key's value ("ramp").
std::string choiceName(const Binding& b, const PlateLoadConfig& c);
/// Sets a Choice key from its name; false (c unchanged) for a name it does not allow.
bool setChoice(const Binding& b, PlateLoadConfig& c, std::string_view name);
/// The names a Choice key allows, in words: "ramp or din18134", "yade, epsd2 or none".
std::string choicesAllowed(const Binding& b);

/// Copies the bound member from src to dst (the value itself, not its text).
void copyField(const Binding& b, PlateLoadConfig& dst, const PlateLoadConfig& src);

/// Every key in file order.
const std::vector<Binding>& bindings();
/// The row of a "section.name" key, or nullptr.
const Binding* findBinding(const std::string& key);
/// Sections in file order; "materials" also stands for its sub-tables' parent.
const std::vector<std::string>& sections();
/// Whether a dotted path is a section ("materials.plate").
bool isSection(const std::string& path);
/// The unit of a key that must exist ("[m]").
const std::string& unitOf(const std::string& key);

std::string sectionOf(const std::string& key);  ///< "materials.plate" of "materials.plate.young"
std::string leafOf(const std::string& key);     ///< "young" of "materials.plate.young"

/// A double in TOML syntax, shortest exact round trip, always with a '.', 'e', "inf" or "nan".
std::string tomlDouble(double v);
/// A TOML basic string, quotes and escapes included.
std::string tomlString(const std::string& v);
/// The value of a key in TOML syntax.
std::string valueText(const Binding& b, const PlateLoadConfig& c);

}  // namespace subgrade::scenarios::detail
