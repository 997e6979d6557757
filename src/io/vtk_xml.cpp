#include "io/vtk_xml.hpp"

#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "io/output_file.hpp"

namespace subgrade::io {

namespace {

constexpr std::size_t kMaxNameLength = 255;
constexpr std::size_t kMaxListed = 5;  // per-element problems quoted before the rest is counted
constexpr std::uint8_t kVtkHexahedron = 12;
constexpr const char* kByteOrder =
    std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";

std::string fmt17(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

void checkName(Problems& pr, const std::string& what, const std::string& name,
               std::set<std::string>& seen) {
  if (name.empty() || name.size() > kMaxNameLength)
    pr.add(what + " name \"" + name + "\": 1-255 characters required");
  if (name.find_first_of(" \t\r\n\v\f\"<>&") != std::string::npos)
    pr.add(what + " name \"" + name + "\": must not contain whitespace or any of \" < > &");
  if (!seen.insert(name).second) pr.add(what + " name \"" + name + "\": used twice");
}

template <class Field>
void checkFields(Problems& pr, const std::string& what, const std::vector<Field>& fields,
                 std::size_t n, std::set<std::string>& seen) {
  for (const auto& f : fields) {
    checkName(pr, what, f.name, seen);
    if (f.values.size() != n)
      pr.add(what + " \"" + f.name + "\": " + std::to_string(f.values.size()) +
             " values, must be " + std::to_string(n));
  }
}

void checkTime(Problems& pr, double time) {
  if (!std::isfinite(time))
    pr.add("time [s] = " + formatValue(time) + " is invalid: allowed finite");
}

void throwNamingFile(const Problems& pr, const std::filesystem::path& file) {
  if (pr.empty()) return;
  Problems prefixed;
  prefixed.addAll(pr.items(), "VTK file " + file.string() + ": ");
  prefixed.throwIfAny();
}

/// Builds the XML header and the appended block in memory, then writes both in one go.
class XmlVtk {
 public:
  XmlVtk(const char* type, double time) : m_type(type) {
    m_head = "<?xml version=\"1.0\"?>\n<VTKFile type=\"" + m_type +
             "\" version=\"1.0\" byte_order=\"" + kByteOrder + "\" header_type=\"UInt64\">\n  <" +
             m_type + ">\n    <FieldData>\n" +
             "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
             "format=\"ascii\">" +
             fmt17(time) + "</DataArray>\n    </FieldData>\n";
  }
  /// Opens an element (e.g. "<Points>") or closes one ("</Points>"), indented by nesting depth.
  void open(const std::string& tag) { m_head += std::string(2 * m_depth++ + 4, ' ') + tag + "\n"; }
  void close(const std::string& tag) {
    m_head += std::string(2 * --m_depth + 4, ' ') + "</" + tag + ">\n";
  }

  void floats(const std::string& name, int components, const double* v, std::size_t count) {
    std::vector<float> f(count);
    for (std::size_t i = 0; i < count; ++i) f[i] = static_cast<float>(v[i]);
    array("Float32", name, components, f.data(), count * sizeof(float));
  }
  void vectors(const std::string& name, const std::vector<Vec3>& v) {
    std::vector<double> flat(3 * v.size());
    for (std::size_t i = 0; i < v.size(); ++i)
      for (int k = 0; k < 3; ++k) flat[3 * i + k] = v[i][k];
    floats(name, 3, flat.data(), flat.size());
  }
  void ints(const std::string& name, const std::vector<std::int32_t>& v) {
    array("Int32", name, 1, v.data(), v.size() * sizeof(std::int32_t));
  }
  void bytes(const std::string& name, const std::vector<std::uint8_t>& v) {
    array("UInt8", name, 1, v.data(), v.size());
  }

  void write(const std::filesystem::path& file) {
    OutputFile out(file);
    const std::string tail_head = "  </" + m_type + ">\n  <AppendedData encoding=\"raw\">\n   _";
    const std::string tail = "\n  </AppendedData>\n</VTKFile>\n";
    auto put = [&](const void* p, std::size_t n) {
      if (n && std::fwrite(p, 1, n, out.get()) != n) throw IoError("cannot write " + file.string());
    };
    put(m_head.data(), m_head.size());
    put(tail_head.data(), tail_head.size());
    put(m_data.data(), m_data.size());
    put(tail.data(), tail.size());
    out.commit();
  }

 private:
  void array(const char* type, const std::string& name, int components, const void* p,
             std::size_t n) {
    m_head += std::string(2 * m_depth + 4, ' ') + "<DataArray type=\"" + std::string(type) +
              "\" Name=\"" + name + "\"" +
              (components > 1 ? " NumberOfComponents=\"" + std::to_string(components) + "\""
                              : std::string()) +
              " format=\"appended\" offset=\"" + std::to_string(m_data.size()) + "\"/>\n";
    const std::uint64_t count = n;
    const auto* c = reinterpret_cast<const char*>(&count);
    m_data.append(c, sizeof count);
    m_data.append(static_cast<const char*>(p), n);
  }

  std::string m_type, m_head, m_data;
  int m_depth = 0;
};

void pointData(XmlVtk& x, const std::vector<VtkScalarField>& scalars,
               const std::vector<VtkVectorField>& vectors, const std::vector<VtkIntField>& ints) {
  std::string tag = "<PointData";
  if (!scalars.empty()) tag += " Scalars=\"" + scalars.front().name + "\"";
  if (!vectors.empty()) tag += " Vectors=\"" + vectors.front().name + "\"";
  x.open(tag + ">");
  for (const auto& f : scalars) x.floats(f.name, 1, f.values.data(), f.values.size());
  for (const auto& f : vectors) x.vectors(f.name, f.values);
  for (const auto& f : ints) x.ints(f.name, f.values);
  x.close("PointData");
}

// ---------------------------------------------------------------------------------------------
// Reading.

std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw IoError("cannot read " + file.string());
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// The attributes of one tag: name="value" pairs.
std::map<std::string, std::string> attributes(const std::string& tag) {
  std::map<std::string, std::string> a;
  std::size_t p = 0;
  while ((p = tag.find('=', p)) != std::string::npos) {
    std::size_t k = p;
    while (k > 0 && tag[k - 1] == ' ') --k;
    std::size_t b = k;
    while (b > 0 && tag[b - 1] != ' ' && tag[b - 1] != '<') --b;
    const std::size_t q1 = tag.find('"', p);
    const std::size_t q2 = q1 == std::string::npos ? q1 : tag.find('"', q1 + 1);
    if (q2 == std::string::npos) break;
    a[tag.substr(b, k - b)] = tag.substr(q1 + 1, q2 - q1 - 1);
    p = q2 + 1;
  }
  return a;
}

long toLong(const std::map<std::string, std::string>& a, const char* key) {
  auto it = a.find(key);
  return it == a.end() ? 0 : std::strtol(it->second.c_str(), nullptr, 10);
}

template <class T>
T load(const char* p, bool swap) {
  T v;
  std::memcpy(&v, p, sizeof v);
  if (swap) {
    char* b = reinterpret_cast<char*>(&v);
    for (std::size_t i = 0; i < sizeof v / 2; ++i) std::swap(b[i], b[sizeof v - 1 - i]);
  }
  return v;
}

std::size_t typeSize(const std::string& t) {
  if (t == "Float32" || t == "Int32") return 4;
  if (t == "Float64" || t == "Int64" || t == "UInt64") return 8;
  if (t == "UInt8") return 1;
  return 0;
}

double decode(const std::string& t, const char* p, bool swap) {
  if (t == "Float32") return load<float>(p, swap);
  if (t == "Float64") return load<double>(p, swap);
  if (t == "Int32") return load<std::int32_t>(p, swap);
  if (t == "Int64") return static_cast<double>(load<std::int64_t>(p, swap));
  if (t == "UInt64") return static_cast<double>(load<std::uint64_t>(p, swap));
  return static_cast<unsigned char>(*p);
}

}  // namespace

void writeVtpPoints(const std::filesystem::path& file, const std::vector<Vec3>& points,
                    const std::vector<VtkScalarField>& scalars,
                    const std::vector<VtkVectorField>& vectors,
                    const std::vector<VtkIntField>& ints, double time) {
  const std::size_t n = points.size();
  Problems pr;
  checkTime(pr, time);
  if (n > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    pr.add(std::to_string(n) + " points exceed the Int32 connectivity");
  std::set<std::string> seen;
  checkFields(pr, "point scalar array", scalars, n, seen);
  checkFields(pr, "point vector array", vectors, n, seen);
  checkFields(pr, "point integer array", ints, n, seen);
  throwNamingFile(pr, file);

  XmlVtk x("PolyData", time);
  x.open("<Piece NumberOfPoints=\"" + std::to_string(n) + "\" NumberOfVerts=\"" +
         std::to_string(n) + "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">");
  pointData(x, scalars, vectors, ints);
  x.open("<Points>");
  x.vectors("Points", points);
  x.close("Points");
  x.open("<Verts>");
  std::vector<std::int32_t> conn(n), offsets(n);
  for (std::size_t i = 0; i < n; ++i) {
    conn[i] = static_cast<std::int32_t>(i);
    offsets[i] = static_cast<std::int32_t>(i + 1);
  }
  x.ints("connectivity", conn);
  x.ints("offsets", offsets);
  x.close("Verts");
  x.close("Piece");
  x.write(file);
}

void writeVtuBoxes(const std::filesystem::path& file, const std::vector<Vec3>& centres,
                   const std::vector<Vec3>& half_extents,
                   const std::vector<VtkScalarField>& cell_scalars, double time) {
  const std::size_t n = centres.size();
  Problems pr;
  checkTime(pr, time);
  if (n > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max() / 8))
    pr.add(std::to_string(n) + " boxes exceed the Int32 connectivity");
  if (half_extents.size() != n)
    pr.add("half_extents: " + std::to_string(half_extents.size()) + " values, must be " +
           std::to_string(n) + " (one per centre)");
  std::size_t bad = 0;
  for (std::size_t i = 0; i < half_extents.size(); ++i) {
    const Vec3& h = half_extents[i];
    if (h.allFinite() && (h.array() >= 0.0).all()) continue;
    if (bad++ < kMaxListed)
      pr.add("half_extents[" + std::to_string(i) + "] = (" + formatValue(h.x()) + ", " +
             formatValue(h.y()) + ", " + formatValue(h.z()) +
             ") m: every component must be finite and >= 0");
  }
  if (bad > kMaxListed)
    pr.add("half_extents: " + std::to_string(bad - kMaxListed) + " more entries invalid");
  std::set<std::string> seen;
  checkFields(pr, "cell scalar array", cell_scalars, n, seen);
  throwNamingFile(pr, file);

  XmlVtk x("UnstructuredGrid", time);
  x.open("<Piece NumberOfPoints=\"" + std::to_string(8 * n) + "\" NumberOfCells=\"" +
         std::to_string(n) + "\">");
  x.open(cell_scalars.empty() ? "<CellData>"
                              : "<CellData Scalars=\"" + cell_scalars.front().name + "\">");
  for (const auto& f : cell_scalars) x.floats(f.name, 1, f.values.data(), f.values.size());
  x.close("CellData");
  std::vector<Vec3> corners;
  corners.reserve(8 * n);
  // VTK_HEXAHEDRON order: bottom face counter-clockwise seen from +z, then the top face above it.
  const double sx[4] = {-1, 1, 1, -1}, sy[4] = {-1, -1, 1, 1};
  for (std::size_t i = 0; i < n; ++i)
    for (double sz : {-1.0, 1.0})
      for (int k = 0; k < 4; ++k)
        corners.push_back(centres[i] + Vec3(sx[k], sy[k], sz).cwiseProduct(half_extents[i]));
  x.open("<Points>");
  x.vectors("Points", corners);
  x.close("Points");
  std::vector<std::int32_t> conn(8 * n), offsets(n);
  for (std::size_t i = 0; i < 8 * n; ++i) conn[i] = static_cast<std::int32_t>(i);
  for (std::size_t i = 0; i < n; ++i) offsets[i] = static_cast<std::int32_t>(8 * (i + 1));
  x.open("<Cells>");
  x.ints("connectivity", conn);
  x.ints("offsets", offsets);
  x.bytes("types", std::vector<std::uint8_t>(n, kVtkHexahedron));
  x.close("Cells");
  x.close("Piece");
  x.write(file);
}

void writeVtpMesh(const std::filesystem::path& file, const std::vector<Vec3>& vertices,
                  const std::vector<std::array<int, 3>>& triangles, double time) {
  const std::size_t nv = vertices.size(), nt = triangles.size();
  Problems pr;
  checkTime(pr, time);
  std::size_t bad = 0;
  for (std::size_t t = 0; t < nt; ++t) {
    bool ok = true;
    for (int v : triangles[t]) ok = ok && v >= 0 && static_cast<std::size_t>(v) < nv;
    if (!ok && bad++ < kMaxListed)
      pr.add("triangles[" + std::to_string(t) + "]: every index must be in [0, " +
             std::to_string(nv) + ")");
  }
  if (bad > kMaxListed)
    pr.add("triangles: " + std::to_string(bad - kMaxListed) + " more with an index out of range");
  throwNamingFile(pr, file);

  XmlVtk x("PolyData", time);
  x.open("<Piece NumberOfPoints=\"" + std::to_string(nv) +
         "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"" +
         std::to_string(nt) + "\">");
  x.open("<Points>");
  x.vectors("Points", vertices);
  x.close("Points");
  std::vector<std::int32_t> conn, offsets;
  for (const auto& tri : triangles) {
    conn.insert(conn.end(), tri.begin(), tri.end());
    offsets.push_back(static_cast<std::int32_t>(conn.size()));
  }
  x.open("<Polys>");
  x.ints("connectivity", conn);
  x.ints("offsets", offsets);
  x.close("Polys");
  x.close("Piece");
  x.write(file);
}

void writePvd(const std::filesystem::path& file, const std::vector<PvdEntry>& entries) {
  Problems pr;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const PvdEntry& e = entries[i];
    if (!std::isfinite(e.time))
      pr.add("entry " + std::to_string(i) + ": time " + formatValue(e.time) + " not finite");
    if (i > 0 && !(e.time > entries[i - 1].time))
      pr.add("entry " + std::to_string(i) + ": time " + formatValue(e.time) +
             " s does not follow " + formatValue(entries[i - 1].time) + " s (times must increase)");
    if (e.file.empty() || e.file.find_first_of("\"<>&\r\n") != std::string::npos)
      pr.add("entry " + std::to_string(i) + ": file \"" + e.file +
             "\" must be non-empty without \" < > & or line breaks");
  }
  if (!pr.empty()) {
    Problems prefixed;
    prefixed.addAll(pr.items(), "PVD file " + file.string() + ": ");
    prefixed.throwIfAny();
  }
  OutputFile out(file);
  out.printf(
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"%s\">\n"
      "  <Collection>\n",
      kByteOrder);
  for (const PvdEntry& e : entries)
    out.printf("    <DataSet timestep=\"%s\" group=\"\" part=\"0\" file=\"%s\"/>\n",
               fmt17(e.time).c_str(), e.file.c_str());
  out.printf("  </Collection>\n</VTKFile>\n");
  out.commit();
}

std::vector<PvdEntry> readPvd(const std::filesystem::path& file) {
  const std::string text = slurp(file);
  std::vector<PvdEntry> entries;
  std::size_t p = 0;
  while ((p = text.find("<DataSet", p)) != std::string::npos) {
    const std::size_t end = text.find('>', p);
    if (end == std::string::npos)
      throw InputError({file.string() + ": unterminated DataSet at byte " + std::to_string(p)});
    const auto a = attributes(text.substr(p, end - p));
    const auto t = a.find("timestep"), f = a.find("file");
    if (t == a.end() || f == a.end())
      throw InputError(
          {file.string() + ": DataSet at byte " + std::to_string(p) + " has no timestep or file"});
    char* stop = nullptr;
    const double time = std::strtod(t->second.c_str(), &stop);
    if (stop == t->second.c_str() || *stop != '\0')
      throw InputError({file.string() + ": timestep \"" + t->second + "\" is not a number"});
    entries.push_back({time, f->second});
    p = end;
  }
  return entries;
}

VtkXmlFile readVtkXml(const std::filesystem::path& file) {
  const std::string bytes = slurp(file);
  const std::string name = file.string();
  auto fail = [&name](const std::string& what) {
    throw InputError({"VTK file " + name + ": " + what});
  };
  const std::size_t app = bytes.find("<AppendedData");
  const std::size_t data = app == std::string::npos ? std::string::npos : bytes.find('_', app);
  if (app != std::string::npos && data == std::string::npos) fail("AppendedData without '_'");
  const std::string head = bytes.substr(0, app);
  if (head.find("<VTKFile") == std::string::npos) fail("not an XML VTK file");

  VtkXmlFile out;
  out.time = std::numeric_limits<double>::quiet_NaN();
  bool swap = false;
  std::vector<std::string> sections;
  std::size_t p = 0;
  while ((p = head.find('<', p)) != std::string::npos) {
    const std::size_t end = head.find('>', p);
    if (end == std::string::npos) fail("unterminated tag at byte " + std::to_string(p));
    const std::string tag = head.substr(p, end - p + 1);
    const bool closing = tag[1] == '/', self_closing = tag[tag.size() - 2] == '/';
    const std::size_t name_end = tag.find_first_of(" />", 1 + (closing ? 1 : 0));
    const std::string tname = tag.substr(1 + (closing ? 1 : 0), name_end - 1 - (closing ? 1 : 0));
    const auto a = attributes(tag);
    p = end + 1;
    if (tname == "?xml") continue;
    if (closing) {
      if (!sections.empty()) sections.pop_back();
      continue;
    }
    if (tname == "VTKFile") {
      out.type = a.count("type") ? a.at("type") : "";
      swap = (a.count("byte_order") && a.at("byte_order") != kByteOrder);
      if (a.count("header_type") && a.at("header_type") != "UInt64")
        fail("only header_type UInt64 is read");
    } else if (tname == "Piece") {
      out.points = toLong(a, "NumberOfPoints");
      out.cells = a.count("NumberOfCells")
                      ? toLong(a, "NumberOfCells")
                      : toLong(a, "NumberOfVerts") + toLong(a, "NumberOfPolys") +
                            toLong(a, "NumberOfLines") + toLong(a, "NumberOfStrips");
    } else if (tname == "DataArray") {
      VtkXmlFile::Array arr;
      arr.type = a.count("type") ? a.at("type") : "";
      const std::size_t size = typeSize(arr.type);
      if (size == 0) fail("DataArray of unknown type \"" + arr.type + "\"");
      arr.components =
          a.count("NumberOfComponents") ? static_cast<int>(toLong(a, "NumberOfComponents")) : 1;
      const std::string aname = a.count("Name") ? a.at("Name") : "";
      const std::string format = a.count("format") ? a.at("format") : "";
      if (format == "appended") {
        if (data == std::string::npos)
          fail("appended array \"" + aname + "\" without AppendedData");
        const std::size_t at = data + 1 + static_cast<std::size_t>(toLong(a, "offset"));
        if (at + 8 > bytes.size())
          fail("array \"" + aname + "\" starts beyond the end of the file");
        const auto count = load<std::uint64_t>(bytes.data() + at, swap);
        if (count > bytes.size() - at - 8)
          fail("array \"" + aname + "\" runs beyond the end of the file");
        if (count % size != 0)
          fail("array \"" + aname + "\": " + std::to_string(count) +
               " bytes is not a whole number of values");
        for (std::size_t i = 0; i < count / size; ++i)
          arr.values.push_back(decode(arr.type, bytes.data() + at + 8 + i * size, swap));
      } else if (format == "ascii") {
        const std::size_t close = head.find("</DataArray>", p);
        if (close == std::string::npos) fail("unterminated ascii array \"" + aname + "\"");
        std::istringstream is(head.substr(p, close - p));
        for (double v; is >> v;) arr.values.push_back(v);
      } else {
        fail("array \"" + aname + "\": format \"" + format +
             "\" is not read (appended raw or ascii)");
      }
      if (arr.components < 1 || arr.values.size() % static_cast<std::size_t>(arr.components) != 0)
        fail("array \"" + aname + "\": " + std::to_string(arr.values.size()) + " values for " +
             std::to_string(arr.components) + " components");
      const std::string section = sections.empty() ? "" : sections.back();
      if (section == "FieldData" && aname == "TimeValue" && !arr.values.empty())
        out.time = arr.values.front();
      out.arrays[section + "/" + aname] = std::move(arr);
    }
    if (!self_closing && tname != "DataArray") sections.push_back(tname);
    if (!self_closing && tname == "DataArray") {
      const std::size_t close = head.find("</DataArray>", p);
      if (close != std::string::npos) p = close + std::strlen("</DataArray>");
    }
  }
  return out;
}

}  // namespace subgrade::io
