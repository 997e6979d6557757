#include "io/csv_reader.hpp"

#include <charconv>
#include <cmath>
#include <fstream>

namespace subgrade::io {

namespace fs = std::filesystem;

namespace {

// Beyond this many bad fields in one file the rest are counted, not listed.
constexpr int kMaxListed = 5;

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur.push_back(c);
    }
  }
  out.push_back(cur);
  for (auto& s : out) {
    const auto a = s.find_first_not_of(" \t");
    const auto b = s.find_last_not_of(" \t");
    s = a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
  }
  return out;
}

bool parseDouble(const std::string& s, double& v, bool allow_non_finite) {
  if (s.empty()) return false;
  const char* first = s.data();
  if (*first == '+') ++first;
  const auto res = std::from_chars(first, s.data() + s.size(), v);
  return res.ec == std::errc() && res.ptr == s.data() + s.size() &&
         (allow_non_finite || std::isfinite(v));
}

std::string joined(const std::vector<std::string>& names) {
  std::string h;
  for (const auto& c : names) h += (h.empty() ? "" : ",") + c;
  return h;
}

}  // namespace

std::map<std::string, std::vector<double>> readNumericCsv(const fs::path& path,
                                                          const std::vector<std::string>& required,
                                                          Problems& problems,
                                                          const CsvReadOptions& options) {
  std::map<std::string, std::vector<double>> cols;
  const std::string name = path.string();
  if (!fs::is_regular_file(path)) {
    problems.add(name + ": file not found");
    return cols;
  }
  std::ifstream f(path);
  if (!f) {
    problems.add(name + ": cannot be opened for reading");
    return cols;
  }
  std::string line;
  if (!std::getline(f, line)) {
    problems.add(name + ": empty file (expected the header " + joined(required) + ")");
    return cols;
  }
  const auto header = splitCsvLine(line);
  std::vector<int> index;
  bool missing = false;
  for (const auto& c : required) {
    int k = -1;
    for (std::size_t h = 0; h < header.size(); ++h) {
      if (header[h] == c) k = static_cast<int>(h);
    }
    if (k < 0) {
      problems.add(name + ": missing column '" + c + "' in the header '" + line + "'");
      missing = true;
    }
    index.push_back(k);
  }
  if (missing) return cols;
  for (const auto& c : required) cols[c];
  const char* what = options.allow_non_finite ? "' is not a number" : "' is not a finite number";
  int bad = 0;
  long line_no = 1;
  long rows = 0;
  while (std::getline(f, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto fields = splitCsvLine(line);
    if (fields.size() != header.size()) {
      if (bad++ < kMaxListed) {
        problems.add(name + ": line " + std::to_string(line_no) + " has " +
                     std::to_string(fields.size()) + " fields, the header has " +
                     std::to_string(header.size()));
      }
      continue;
    }
    ++rows;
    for (std::size_t c = 0; c < required.size(); ++c) {
      double v = 0.0;
      const auto& s = fields[static_cast<std::size_t>(index[c])];
      if (!parseDouble(s, v, options.allow_non_finite)) {
        if (bad++ < kMaxListed) {
          problems.add(name + ": line " + std::to_string(line_no) + ", column '" + required[c] +
                       "': '" + s + what);
        }
        v = 0.0;
      }
      cols[required[c]].push_back(v);
    }
  }
  if (bad > kMaxListed)
    problems.add(name + ": " + std::to_string(bad - kMaxListed) + " more bad fields");
  if (rows == 0 && !options.allow_empty) problems.add(name + ": no data rows (the table is empty)");
  return cols;
}

}  // namespace subgrade::io
