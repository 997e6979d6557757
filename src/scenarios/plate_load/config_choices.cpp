// The config's choices (loading.protocol, plate.dofs, ...): their names in config files, parsed
// into the enums once where they are read, and the table's accessors for the keys bound to them.
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

#include "core/error.hpp"
#include "rheology/hertz_mindlin.hpp"
#include "scenarios/plate_load/config_keys.hpp"

namespace subgrade::scenarios {

namespace {

// The values of each choice, in the order the messages list them.
constexpr LoadingProtocol kProtocols[] = {LoadingProtocol::Ramp, LoadingProtocol::Din18134,
                                          LoadingProtocol::Cyclic};
constexpr PlateDofs kPlateDofs[] = {PlateDofs::Guided, PlateDofs::Free, PlateDofs::Vertical};
constexpr FaceRadius kFaceRadii[] = {FaceRadius::Hertz, FaceRadius::Yade};
constexpr rheology::RollingModel kRollingModels[] = {rheology::RollingModel::YadeMindlin,
                                                     rheology::RollingModel::Epsd2,
                                                     rheology::RollingModel::None};
constexpr SettleUntil kSettleUntils[] = {SettleUntil::Time, SettleUntil::Rest};
constexpr FoundationModel kFoundationModels[] = {FoundationModel::Burgers,
                                                 FoundationModel::KelvinChain};

const char* nameOf(LoadingProtocol v) { return loadingProtocolName(v); }
const char* nameOf(PlateDofs v) { return plateDofsName(v); }
const char* nameOf(FaceRadius v) { return faceRadiusName(v); }
const char* nameOf(rheology::RollingModel v) { return rheology::rollingModelName(v); }
const char* nameOf(SettleUntil v) { return settleUntilName(v); }
const char* nameOf(FoundationModel v) { return foundationModelName(v); }

template <class E, std::size_t N>
std::optional<E> parseChoice(const E (&values)[N], std::string_view name) {
  for (const E v : values)
    if (name == nameOf(v)) return v;
  return std::nullopt;
}

template <class E, std::size_t N>
std::string allowedText(const E (&values)[N]) {
  std::string s;
  for (std::size_t i = 0; i < N; ++i)
    s += (i == 0 ? "" : i + 1 == N ? " or " : ", ") + std::string(nameOf(values[i]));
  return s;
}

template <class E>
constexpr bool kIsChoice =
    std::is_same_v<E, LoadingProtocol> || std::is_same_v<E, PlateDofs> ||
    std::is_same_v<E, FaceRadius> || std::is_same_v<E, rheology::RollingModel> ||
    std::is_same_v<E, SettleUntil> || std::is_same_v<E, FoundationModel>;

template <class E>
const auto& choiceValues() {
  if constexpr (std::is_same_v<E, LoadingProtocol>)
    return kProtocols;
  else if constexpr (std::is_same_v<E, PlateDofs>)
    return kPlateDofs;
  else if constexpr (std::is_same_v<E, FaceRadius>)
    return kFaceRadii;
  else if constexpr (std::is_same_v<E, SettleUntil>)
    return kSettleUntils;
  else if constexpr (std::is_same_v<E, FoundationModel>)
    return kFoundationModels;
  else
    return kRollingModels;
}

}  // namespace

const char* loadingProtocolName(LoadingProtocol p) {
  switch (p) {
    case LoadingProtocol::Ramp:
      return "ramp";
    case LoadingProtocol::Din18134:
      return "din18134";
    case LoadingProtocol::Cyclic:
      return "cyclic";
  }
  return "?";
}
const char* plateDofsName(PlateDofs d) {
  switch (d) {
    case PlateDofs::Guided:
      return "guided";
    case PlateDofs::Free:
      return "free";
    case PlateDofs::Vertical:
      return "vertical";
  }
  return "?";
}
const char* faceRadiusName(FaceRadius f) {
  switch (f) {
    case FaceRadius::Hertz:
      return "hertz";
    case FaceRadius::Yade:
      return "yade";
  }
  return "?";
}
const char* settleUntilName(SettleUntil s) {
  switch (s) {
    case SettleUntil::Time:
      return "time";
    case SettleUntil::Rest:
      return "rest";
  }
  return "?";
}
const char* foundationModelName(FoundationModel m) {
  switch (m) {
    case FoundationModel::Burgers:
      return "burgers";
    case FoundationModel::KelvinChain:
      return "kelvin_chain";
  }
  return "?";
}
std::optional<LoadingProtocol> parseLoadingProtocol(std::string_view name) {
  return parseChoice(kProtocols, name);
}
std::optional<PlateDofs> parsePlateDofs(std::string_view name) {
  return parseChoice(kPlateDofs, name);
}
std::optional<FaceRadius> parseFaceRadius(std::string_view name) {
  return parseChoice(kFaceRadii, name);
}
std::optional<rheology::RollingModel> parseRollingModel(std::string_view name) {
  return parseChoice(kRollingModels, name);
}

namespace detail {

std::string choiceName(const Binding& b, const PlateLoadConfig& c) {
  return std::visit(
      [&c](const auto& p) -> std::string {
        using P = std::decay_t<decltype(p)>;
        if constexpr (std::is_member_object_pointer_v<P>) {
          using E = std::remove_cvref_t<decltype(c.*p)>;
          if constexpr (kIsChoice<E>) return nameOf(c.*p);
        }
        SUBGRADE_ASSERT(false, "choiceName of a key that is not a choice");
        return {};
      },
      b.field);
}

bool setChoice(const Binding& b, PlateLoadConfig& c, std::string_view name) {
  return std::visit(
      [&c, name](const auto& p) {
        using P = std::decay_t<decltype(p)>;
        if constexpr (std::is_member_object_pointer_v<P>) {
          using E = std::remove_cvref_t<decltype(c.*p)>;
          if constexpr (kIsChoice<E>) {
            const std::optional<E> v = parseChoice(choiceValues<E>(), name);
            if (v) c.*p = *v;
            return v.has_value();
          }
        }
        SUBGRADE_ASSERT(false, "setChoice of a key that is not a choice");
        return false;
      },
      b.field);
}

std::string choicesAllowed(const Binding& b) {
  return std::visit(
      [](const auto& p) -> std::string {
        using P = std::decay_t<decltype(p)>;
        if constexpr (std::is_member_object_pointer_v<P>) {
          using E = std::remove_cvref_t<decltype(PlateLoadConfig{}.*p)>;
          if constexpr (kIsChoice<E>) return allowedText(choiceValues<E>());
        }
        SUBGRADE_ASSERT(false, "choicesAllowed of a key that is not a choice");
        return {};
      },
      b.field);
}

}  // namespace detail
}  // namespace subgrade::scenarios
