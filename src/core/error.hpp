#pragma once
/// Error types. Bad input: InputError with every problem listed (apps print them and exit 2).
/// I/O failure: IoError. Broken invariants: SUBGRADE_ASSERT.
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace subgrade {

/// Bad user input: carries every problem found, one line each.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<std::string> problems);
  const std::vector<std::string>& problems() const { return m_problems; }

 private:
  std::vector<std::string> m_problems;
};

/// A file could not be read or written.
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Collects validation problems; throws InputError with all of them at once.
class Problems {
 public:
  void add(std::string problem) { m_items.push_back(std::move(problem)); }
  /// Adds every problem of another list, prefixed (e.g. "support: ").
  void addAll(const std::vector<std::string>& items, const std::string& prefix = {});
  bool empty() const { return m_items.empty(); }
  const std::vector<std::string>& items() const { return m_items; }
  void throwIfAny() const;

 private:
  std::vector<std::string> m_items;
};

/// Formats a double the way error messages quote values (shortest round-trip form).
std::string formatValue(double v);

/// Adds "NAME = v is invalid: allowed finite > 0" unless v is finite and positive. NAME carries
/// the unit, e.g. "dt [s]".
void requirePositive(Problems& pr, const std::string& name, double v);

[[noreturn]] void assertFail(const char* expr, const char* file, int line, const char* msg);

}  // namespace subgrade

#define SUBGRADE_ASSERT(expr, msg) \
  ((expr) ? static_cast<void>(0) : ::subgrade::assertFail(#expr, __FILE__, __LINE__, msg))
