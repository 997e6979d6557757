#include "io/vtk_writer.hpp"

#include <bit>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <set>
#include <string_view>

#include "core/error.hpp"
#include "io/output_file.hpp"

namespace subgrade::io {

namespace {

constexpr std::size_t kMaxNameLength = 255;  // legacy readers use 256-character line buffers
constexpr std::size_t kIntMax = static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max());
constexpr std::int32_t kVtkHexahedron = 12;
constexpr std::size_t kMaxListed = 5;  // per-element problems quoted before the rest is counted

std::uint64_t toBigEndian(std::uint64_t v) {
  if constexpr (std::endian::native == std::endian::little) return __builtin_bswap64(v);
  return v;
}
std::uint32_t toBigEndian(std::uint32_t v) {
  if constexpr (std::endian::native == std::endian::little) return __builtin_bswap32(v);
  return v;
}

std::string vecText(const Vec3& v) {
  return "(" + formatValue(v.x()) + ", " + formatValue(v.y()) + ", " + formatValue(v.z()) + ")";
}

// Buffers the whole file (text lines and big-endian binary blocks) in a fixed 64 KiB block so a
// 55,000-particle file costs a few hundred fwrite calls and no allocation per value.
class VtkSink {
 public:
  explicit VtkSink(const std::filesystem::path& file) : m_path(file), m_out(file) {}

  void text(std::string_view s) {
    for (char c : s) {
      if (m_used == sizeof m_buf) flush();
      m_buf[m_used++] = static_cast<unsigned char>(c);
    }
  }
  void line(const std::string& s) {
    text(s);
    text("\n");
  }
  void putDouble(double v) { putWord(toBigEndian(std::bit_cast<std::uint64_t>(v))); }
  void putInt(std::int32_t v) { putWord(toBigEndian(std::bit_cast<std::uint32_t>(v))); }
  void putVec(const Vec3& v) {
    putDouble(v.x());
    putDouble(v.y());
    putDouble(v.z());
  }
  void commit() {
    flush();
    m_out.commit();
  }

 private:
  template <class Word>
  void putWord(Word w) {
    if (m_used + sizeof w > sizeof m_buf) flush();
    std::memcpy(m_buf + m_used, &w, sizeof w);
    m_used += sizeof w;
  }
  void flush() {
    if (m_used == 0) return;
    if (std::fwrite(m_buf, 1, m_used, m_out.get()) != m_used)
      throw IoError("cannot write " + m_path.string() + ": " + std::strerror(errno));
    m_used = 0;
  }

  std::filesystem::path m_path;
  OutputFile m_out;
  unsigned char m_buf[1 << 16];
  std::size_t m_used = 0;
};

void checkTitle(Problems& problems, const std::string& title) {
  if (title.size() > kMaxNameLength)
    problems.add("title: " + std::to_string(title.size()) + " characters, at most " +
                 std::to_string(kMaxNameLength) + " allowed");
  if (title.find_first_of("\r\n") != std::string::npos)
    problems.add("title \"" + title + "\": must be a single line (no line break)");
}

void checkName(Problems& problems, const std::string& what, const std::string& name,
               std::set<std::string>& seen) {
  if (name.empty()) {
    problems.add(what +
                 " name is empty: a name of 1-255 characters without whitespace is required");
    return;
  }
  if (name.size() > kMaxNameLength)
    problems.add(what + " name \"" + name + "\": " + std::to_string(name.size()) +
                 " characters, at most " + std::to_string(kMaxNameLength) + " allowed");
  if (name.find_first_of(" \t\r\n\v\f") != std::string::npos)
    problems.add(what + " name \"" + name + "\": must not contain whitespace");
  // Legacy readers decode "%xx" in names (their escape for spaces), so '%' would be altered.
  if (name.find('%') != std::string::npos)
    problems.add(what + " name \"" + name + "\": must not contain '%'");
  if (!seen.insert(name).second) problems.add(what + " name \"" + name + "\": used twice");
}

void checkScalars(Problems& problems, const std::string& what,
                  const std::vector<VtkScalarField>& fields, std::size_t expected,
                  const std::string& per, std::set<std::string>& seen) {
  for (const auto& f : fields) {
    checkName(problems, what, f.name, seen);
    if (f.values.size() != expected)
      problems.add(what + " \"" + f.name + "\": " + std::to_string(f.values.size()) +
                   " values, must be " + std::to_string(expected) + " (one per " + per + ")");
  }
}

void checkCount(Problems& problems, const std::string& what, std::size_t count,
                std::size_t ints_per_item) {
  if (count > kIntMax / ints_per_item)
    problems.add(what + ": " + std::to_string(count) +
                 " items exceed the 32-bit index range of the legacy VTK format (at most " +
                 std::to_string(kIntMax / ints_per_item) + ")");
}

/// Every problem, each prefixed with the file it concerns; nothing is written.
void throwNamingFile(const Problems& problems, const std::filesystem::path& file) {
  if (problems.empty()) return;
  Problems prefixed;
  prefixed.addAll(problems.items(), "VTK file " + file.string() + ": ");
  prefixed.throwIfAny();
}

void writeHeader(VtkSink& sink, const std::string& title, const char* dataset) {
  sink.line("# vtk DataFile Version 3.0");
  sink.line(title);
  sink.line("BINARY");
  sink.line(std::string("DATASET ") + dataset);
}

/// The POINTS block: coordinates as big-endian doubles.
void writePoints(VtkSink& sink, const std::vector<Vec3>& points) {
  sink.line("POINTS " + std::to_string(points.size()) + " double");
  for (const Vec3& p : points) sink.putVec(p);
  sink.text("\n");
}

void writeScalarArrays(VtkSink& sink, const std::vector<VtkScalarField>& fields) {
  for (const auto& f : fields) {
    sink.line("SCALARS " + f.name + " double 1");
    sink.line("LOOKUP_TABLE default");
    for (double v : f.values) sink.putDouble(v);
    sink.text("\n");
  }
}

}  // namespace

void writeVtkPoints(const std::filesystem::path& file, const std::vector<Vec3>& points,
                    const std::vector<VtkScalarField>& scalars,
                    const std::vector<VtkVectorField>& vectors, const std::string& title,
                    const std::vector<VtkIntField>& ints) {
  const std::size_t n = points.size();
  Problems problems;
  checkTitle(problems, title);
  checkCount(problems, "points", n, 2);
  std::set<std::string> seen;
  checkScalars(problems, "point scalar array", scalars, n, "point", seen);
  for (const auto& f : ints) {
    checkName(problems, "point integer array", f.name, seen);
    if (f.values.size() != n)
      problems.add("point integer array \"" + f.name + "\": " + std::to_string(f.values.size()) +
                   " values, must be " + std::to_string(n) + " (one per point)");
  }
  for (const auto& f : vectors) {
    checkName(problems, "point vector array", f.name, seen);
    if (f.values.size() != n)
      problems.add("point vector array \"" + f.name + "\": " + std::to_string(f.values.size()) +
                   " values, must be " + std::to_string(n) + " (one per point)");
  }
  throwNamingFile(problems, file);

  VtkSink sink(file);
  writeHeader(sink, title, "POLYDATA");
  writePoints(sink, points);
  // One single-point cell per particle: "1 i".
  sink.line("VERTICES " + std::to_string(n) + " " + std::to_string(2 * n));
  for (std::size_t i = 0; i < n; ++i) {
    sink.putInt(1);
    sink.putInt(static_cast<std::int32_t>(i));
  }
  sink.text("\n");
  if (!scalars.empty() || !vectors.empty() || !ints.empty()) {
    sink.line("POINT_DATA " + std::to_string(n));
    writeScalarArrays(sink, scalars);
    for (const auto& f : ints) {
      sink.line("SCALARS " + f.name + " int 1");
      sink.line("LOOKUP_TABLE default");
      for (std::int32_t v : f.values) sink.putInt(v);
      sink.text("\n");
    }
    for (const auto& f : vectors) {
      sink.line("VECTORS " + f.name + " double");
      for (const Vec3& v : f.values) sink.putVec(v);
      sink.text("\n");
    }
  }
  sink.commit();
}

void writeVtkBoxes(const std::filesystem::path& file, const std::vector<Vec3>& centres,
                   const std::vector<Vec3>& half_extents,
                   const std::vector<VtkScalarField>& cell_scalars, const std::string& title) {
  const std::size_t n = centres.size();
  Problems problems;
  checkTitle(problems, title);
  checkCount(problems, "boxes", n, 9);
  if (half_extents.size() != n)
    problems.add("half_extents: " + std::to_string(half_extents.size()) + " values, must be " +
                 std::to_string(n) + " (one per centre)");
  std::size_t bad = 0;
  for (std::size_t i = 0; i < half_extents.size(); ++i) {
    const Vec3& h = half_extents[i];
    if (h.allFinite() && (h.array() >= 0.0).all()) continue;
    if (bad++ < kMaxListed)
      problems.add("half_extents[" + std::to_string(i) + "] = " + vecText(h) +
                   " m: every component must be finite and >= 0");
  }
  if (bad > kMaxListed)
    problems.add("half_extents: " + std::to_string(bad - kMaxListed) +
                 " more entries not finite or negative");
  std::set<std::string> seen;
  checkScalars(problems, "cell scalar array", cell_scalars, n, "box", seen);
  throwNamingFile(problems, file);

  VtkSink sink(file);
  writeHeader(sink, title, "UNSTRUCTURED_GRID");
  sink.line("POINTS " + std::to_string(8 * n) + " double");
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& c = centres[i];
    const Vec3& h = half_extents[i];
    // VTK_HEXAHEDRON order: bottom face counter-clockwise seen from +z, then the top face above it.
    const double sx[4] = {-1, 1, 1, -1}, sy[4] = {-1, -1, 1, 1};
    for (double sz : {-1.0, 1.0})
      for (int k = 0; k < 4; ++k)
        sink.putVec(Vec3(c.x() + sx[k] * h.x(), c.y() + sy[k] * h.y(), c.z() + sz * h.z()));
  }
  sink.text("\n");
  sink.line("CELLS " + std::to_string(n) + " " + std::to_string(9 * n));
  for (std::size_t i = 0; i < n; ++i) {
    sink.putInt(8);
    for (std::size_t k = 0; k < 8; ++k) sink.putInt(static_cast<std::int32_t>(8 * i + k));
  }
  sink.text("\n");
  sink.line("CELL_TYPES " + std::to_string(n));
  for (std::size_t i = 0; i < n; ++i) sink.putInt(kVtkHexahedron);
  sink.text("\n");
  if (!cell_scalars.empty()) {
    sink.line("CELL_DATA " + std::to_string(n));
    writeScalarArrays(sink, cell_scalars);
  }
  sink.commit();
}

void writeVtkMesh(const std::filesystem::path& file, const std::vector<Vec3>& vertices,
                  const std::vector<std::array<int, 3>>& triangles, const std::string& title) {
  const std::size_t nv = vertices.size(), nt = triangles.size();
  Problems problems;
  checkTitle(problems, title);
  checkCount(problems, "vertices", nv, 1);
  checkCount(problems, "triangles", nt, 4);
  std::size_t bad = 0;
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& tri = triangles[t];
    bool ok = true;
    for (int v : tri) ok = ok && v >= 0 && static_cast<std::size_t>(v) < nv;
    if (ok) continue;
    if (bad++ < kMaxListed)
      problems.add("triangles[" + std::to_string(t) + "] = (" + std::to_string(tri[0]) + ", " +
                   std::to_string(tri[1]) + ", " + std::to_string(tri[2]) +
                   "): every index must be in [0, " + std::to_string(nv) + ")");
  }
  if (bad > kMaxListed)
    problems.add("triangles: " + std::to_string(bad - kMaxListed) +
                 " more with a vertex index out of range");
  throwNamingFile(problems, file);

  VtkSink sink(file);
  writeHeader(sink, title, "POLYDATA");
  writePoints(sink, vertices);
  sink.line("POLYGONS " + std::to_string(nt) + " " + std::to_string(4 * nt));
  for (const auto& tri : triangles) {
    sink.putInt(3);
    for (int v : tri) sink.putInt(v);
  }
  sink.text("\n");
  sink.commit();
}

}  // namespace subgrade::io
