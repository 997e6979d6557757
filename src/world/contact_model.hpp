#pragma once
/// How two materials interact: the contact model of a material pair, and the symmetric table of
/// them that the world keeps. No world needed: the scenario layer's pre-run checks use these too.
#include <cstdint>
#include <vector>

#include "rheology/hertz_mindlin.hpp"
#include "rheology/linear_contact.hpp"

namespace subgrade::world {

using MaterialId = int;

/// How two materials interact.
struct ContactModel {
  enum class Kind : std::uint8_t { None, Linear, HertzMindlin };
  Kind kind = Kind::None;
  rheology::LinearContactParams linear;
  rheology::HertzMindlinPair hertz;
  static ContactModel makeLinear(const rheology::LinearContactParams& p) {
    ContactModel m;
    m.kind = Kind::Linear;
    m.linear = p;
    return m;
  }
  static ContactModel makeHertz(const rheology::HertzMindlinPair& p) {
    ContactModel m;
    m.kind = Kind::HertzMindlin;
    m.hertz = p;
    return m;
  }
};

/// The contact model of every pair of materials, n_materials^2 entries (symmetric); pairs never
/// set have Kind::None and do not interact.
class ContactModelTable {
 public:
  /// Sets the model of (a, b) and (b, a), growing the table to cover both ids (ids >= 0).
  void set(MaterialId a, MaterialId b, const ContactModel& model);
  /// Number of materials the table covers [-].
  int materialCount() const { return m_n; }
  /// The model of materials (a, b), both below materialCount().
  const ContactModel& at(MaterialId a, MaterialId b) const { return m_models[a * m_n + b]; }
  /// The row-major table (materialCount()^2 entries), for loops that index it themselves.
  const ContactModel* data() const { return m_models.data(); }
  /// True if materials a and b have a contact model (any ids >= 0).
  bool interacts(MaterialId a, MaterialId b) const {
    if (m_n == 0 || a >= m_n || b >= m_n) return false;
    return at(a, b).kind != ContactModel::Kind::None;
  }

 private:
  std::vector<ContactModel> m_models;  // m_n^2, row-major
  int m_n = 0;
};

}  // namespace subgrade::world
