#include "core/error.hpp"

#include <charconv>
#include <cmath>

namespace subgrade {

namespace {
std::string joinLines(const std::vector<std::string>& problems) {
  std::string s;
  for (const auto& p : problems) {
    if (!s.empty()) s += '\n';
    s += p;
  }
  return s;
}
}  // namespace

InputError::InputError(std::vector<std::string> problems)
    : std::runtime_error(joinLines(problems)), m_problems(std::move(problems)) {}

void Problems::addAll(const std::vector<std::string>& items, const std::string& prefix) {
  for (const auto& i : items) m_items.push_back(prefix + i);
}

void Problems::throwIfAny() const {
  if (!m_items.empty()) throw InputError(m_items);
}

std::string formatValue(double v) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

void requirePositive(Problems& pr, const std::string& name, double v) {
  if (!(std::isfinite(v) && v > 0.0))
    pr.add(name + " = " + formatValue(v) + " is invalid: allowed finite > 0");
}

void assertFail(const char* expr, const char* file, int line, const char* msg) {
  std::fprintf(stderr, "subgrade: internal error: %s (%s) at %s:%d\n", msg, expr, file, line);
  std::abort();
}

}  // namespace subgrade
