#include "world/contact_model.hpp"

#include <algorithm>
#include <utility>

namespace subgrade::world {

void ContactModelTable::set(MaterialId a, MaterialId b, const ContactModel& model) {
  const int n = std::max({m_n, a + 1, b + 1});
  if (n != m_n) {
    std::vector<ContactModel> grown(static_cast<size_t>(n * n));
    for (int i = 0; i < m_n; ++i)
      for (int j = 0; j < m_n; ++j) grown[i * n + j] = m_models[i * m_n + j];
    m_models = std::move(grown);
    m_n = n;
  }
  m_models[a * n + b] = model;
  m_models[b * n + a] = model;
}

}  // namespace subgrade::world
