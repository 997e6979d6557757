#include "io/packing_file.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <string_view>

#include "core/error.hpp"

namespace subgrade::io {

void writePackingFile(const std::filesystem::path& path, const std::vector<Sphere>& spheres) {
  writePackingFile(path, spheres,
                   {"subgrade packing: one sphere per line, x y z r [m]",
                    std::to_string(spheres.size()) + " spheres"});
}

void writePackingFile(const std::filesystem::path& path, const std::vector<Sphere>& spheres,
                      const std::vector<std::string>& header) {
  const std::string where = "packing file '" + path.string() + "'";
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) throw IoError("cannot write " + where + ": " + std::strerror(errno));
  bool ok = true;
  for (const std::string& line : header) ok = ok && std::fprintf(f, "# %s\n", line.c_str()) > 0;
  for (const Sphere& sp : spheres) {
    if (!ok) break;
    // %.17g: 17 significant digits always read back to the same double.
    ok = std::fprintf(f, "%.17g %.17g %.17g %.17g\n", sp.center.x(), sp.center.y(), sp.center.z(),
                      sp.radius) > 0;
  }
  const int saved_errno = errno;
  ok = (std::fclose(f) == 0) && ok;
  if (!ok) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw IoError("cannot write " + where + ": " + std::strerror(saved_errno));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw IoError("cannot write " + where + ": " + ec.message());
  }
}

namespace {

constexpr std::size_t kMaxBadLines = 20;

bool parseNumber(std::string_view token, double& value) {
  // from_chars rejects a leading '+'; accept it as other readers do.
  if (token.size() > 1 && token.front() == '+') token.remove_prefix(1);
  const auto res = std::from_chars(token.data(), token.data() + token.size(), value);
  return res.ec == std::errc() && res.ptr == token.data() + token.size();
}

// Text in single quotes, cut after `shown` characters. Built by append: GCC 12 warns falsely
// (-Wrestrict) on "'" + std::string(...).
std::string quoteText(std::string_view text, std::size_t shown = 80) {
  std::string q = "'";
  q.append(text.substr(0, shown));
  if (text.size() > shown) q += "...";
  q += '\'';
  return q;
}

}  // namespace

PackingFile readPackingFileLines(const std::filesystem::path& path) {
  const std::string where = "packing file '" + path.string() + "'";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw IoError("cannot read " + where + ": " +
                  (std::filesystem::exists(path, ec) ? "not a regular file" : "no such file"));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot read " + where + ": " + std::strerror(errno));

  PackingFile out;
  std::vector<std::string> bad;
  std::size_t n_bad = 0;
  std::string line;
  std::size_t line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;

    std::vector<std::string_view> tokens;
    const std::string_view view(line);
    for (std::size_t pos = first; pos < view.size();) {
      const std::size_t end = std::min(view.find_first_of(" \t", pos), view.size());
      tokens.push_back(view.substr(pos, end - pos));
      pos = view.find_first_not_of(" \t", end);
    }
    std::string problem;
    double v[4] = {0.0, 0.0, 0.0, 0.0};
    if (tokens.size() != 4) {
      problem =
          "expected 4 numbers x y z r [m], found " + std::to_string(tokens.size()) + " fields";
    } else {
      for (int k = 0; k < 4 && problem.empty(); ++k) {
        if (!parseNumber(tokens[k], v[k]))
          problem = quoteText(tokens[k]) + " is not a number";
        else if (!std::isfinite(v[k]))
          problem = quoteText(tokens[k]) + " is not finite";
      }
      if (problem.empty() && v[3] <= 0.0)
        problem = "radius r = " + formatValue(v[3]) + " m, must be > 0";
    }
    if (!problem.empty()) {
      if (bad.size() < kMaxBadLines)
        bad.push_back(where + " line " + std::to_string(line_no) + ": " + problem + ": " +
                      quoteText(line));
      ++n_bad;
      continue;
    }
    out.spheres.push_back(Sphere{Vec3(v[0], v[1], v[2]), v[3]});
    out.lines.push_back(line_no);
  }
  if (in.bad()) throw IoError("cannot read " + where + ": read error");
  if (n_bad > bad.size())
    bad.push_back(where + ": ... and " + std::to_string(n_bad - bad.size()) + " more bad lines");
  if (n_bad == 0 && out.spheres.empty()) bad.push_back(where + " holds no spheres");
  if (!bad.empty()) throw InputError(std::move(bad));
  return out;
}

std::vector<Sphere> readPackingFile(const std::filesystem::path& path) {
  return readPackingFileLines(path).spheres;
}

std::string packingHash(const std::vector<Sphere>& spheres) {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a 64 offset basis
  auto feed = [&h](double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    for (int k = 0; k < 8; ++k) {
      h ^= (bits >> (8 * k)) & 0xffu;  // little-endian byte order on every host
      h *= 1099511628211ull;           // FNV-1a 64 prime
    }
  };
  for (const Sphere& sp : spheres) {
    feed(sp.center.x());
    feed(sp.center.y());
    feed(sp.center.z());
    feed(sp.radius);
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

}  // namespace subgrade::io
