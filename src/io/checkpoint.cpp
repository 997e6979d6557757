#include "io/checkpoint.hpp"

#include <algorithm>
#include <bit>
#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <set>
#include <system_error>

#include "core/error.hpp"
#include "io/checkpoint_stream.hpp"
#include "io/output_file.hpp"

namespace subgrade::io {

namespace {

using detail::CheckpointSink;
using detail::CheckpointSource;
using detail::kHashOffset;

constexpr char kMagic[] = "SUBGRADE-CKPT";
constexpr std::size_t kMagicLength = sizeof kMagic - 1;  // 13, the NUL is written as byte 13
constexpr std::uint32_t kByteOrderMark = 0x01020304u;
constexpr std::size_t kHeaderSize = 40;
constexpr std::size_t kDoublesPerBurgers = 3;

constexpr std::size_t kBodyRecord = 1 + 8 + 3 * 8 + 4 * 8 + 7 * 3 * 8;      // 233
constexpr std::size_t kPairRecord = 2 * 4 + 3 * 8 + 3 * 8 + 8 + 3 * 8;      // 88
constexpr std::size_t kSupportRecord = 3 * 8 + 3 * kDoublesPerBurgers * 8;  // 96
constexpr std::size_t kSectionHead = 4 + 8;

static_assert(sizeof(double) == 8 && std::numeric_limits<double>::is_iec559,
              "checkpoints store IEEE-754 binary64 doubles");
static_assert(sizeof(BodyId) == 4);
static_assert(sizeof(rheology::BurgersState) == kDoublesPerBurgers * sizeof(double),
              "BurgersState changed: update the checkpoint format and its version");

std::string hex(std::uint64_t v) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "0x%016llx", static_cast<unsigned long long>(v));
  return buf;
}

std::size_t stringSize(const std::string& s) { return 8 + s.size(); }

// The tile index K of a version 1 scalar "release_hold_K" (K written by std::to_string: no sign,
// no leading zero), or nothing for any other name.
std::optional<std::size_t> releaseHoldIndex(std::string_view name) {
  constexpr std::string_view kPrefix = "release_hold_";
  if (name.size() <= kPrefix.size() || name.substr(0, kPrefix.size()) != kPrefix)
    return std::nullopt;
  const std::string_view digits = name.substr(kPrefix.size());
  if (digits.size() > 1 && digits.front() == '0') return std::nullopt;
  std::size_t k = 0;
  const auto res = std::from_chars(digits.data(), digits.data() + digits.size(), k);
  if (res.ec != std::errc() || res.ptr != digits.data() + digits.size()) return std::nullopt;
  return k;
}

// Version 1 stored the per-tile release hold as the scalars "release_hold_0" ..
// "release_hold_{n-1}": they become the array kReleaseHoldArray when they are exactly those n
// names (otherwise they stay scalars, and the reader of the checkpoint finds no array).
void releaseHoldScalarsToArray(Checkpoint& c) {
  std::vector<double> values;
  std::vector<bool> seen;
  std::size_t found = 0;
  for (const auto& [name, value] : c.scalars) {
    const auto k = releaseHoldIndex(name);
    if (!k) continue;
    if (*k >= c.scalars.size()) return;  // an index beyond the count: not the n names
    if (values.size() <= *k) {
      values.resize(*k + 1);
      seen.resize(*k + 1, false);
    }
    if (seen[*k]) return;
    seen[*k] = true;
    values[*k] = value;
    ++found;
  }
  if (found == 0 || found != values.size()) return;
  std::erase_if(c.scalars, [](const std::pair<std::string, double>& v) {
    return releaseHoldIndex(v.first).has_value();
  });
  c.arrays.emplace_back(std::string(kReleaseHoldArray), std::move(values));
}

// Closes the file on every path out of readCheckpoint.
struct FileCloser {
  std::FILE* f;
  ~FileCloser() { std::fclose(f); }
};

}  // namespace

void writeCheckpoint(const std::filesystem::path& file, const Checkpoint& c) {
  Problems problems;
  if (c.support_reference.size() != c.support_states.size())
    problems.add("support_reference has " + std::to_string(c.support_reference.size()) +
                 " entries and support_states " + std::to_string(c.support_states.size()) +
                 ": both must have one per supported body");
  std::set<std::string_view> names;
  for (std::size_t i = 0; i < c.scalars.size(); ++i) {
    const std::string& name = c.scalars[i].first;
    if (name.empty())
      problems.add("scalars[" + std::to_string(i) + "]: the name is empty");
    else if (!names.insert(name).second)
      problems.add("scalars[" + std::to_string(i) + "] \"" + name + "\": name used twice");
  }
  std::set<std::string_view> array_names;
  for (std::size_t i = 0; i < c.arrays.size(); ++i) {
    const std::string& name = c.arrays[i].first;
    if (name.empty())
      problems.add("arrays[" + std::to_string(i) + "]: the name is empty");
    else if (!array_names.insert(name).second)
      problems.add("arrays[" + std::to_string(i) + "] \"" + name + "\": name used twice");
  }
  if (!problems.empty()) {
    Problems prefixed;
    prefixed.addAll(problems.items(), "checkpoint " + file.string() + ": ");
    prefixed.throwIfAny();
  }

  const world::WorldState& w = c.world;
  const std::size_t meta = stringSize(c.label) + stringSize(c.config_fingerprint);
  const std::size_t time = 8 + 8 + 1 + 8;
  const std::size_t body = 8 + w.bodies.size() * kBodyRecord;
  const std::size_t pair = 8 + w.pairs.size() * kPairRecord;
  const std::size_t supp = 8 + c.support_reference.size() * kSupportRecord;
  std::size_t scal = 8;
  for (const auto& [name, value] : c.scalars) scal += stringSize(name) + 8;
  std::size_t arry = 8;
  for (const auto& [name, values] : c.arrays) arry += stringSize(name) + 8 + values.size() * 8;
  const std::size_t payload = 7 * kSectionHead + meta + time + body + pair + supp + scal + arry;

  CheckpointSink out(file);
  // Header; the hash is patched in by commit().
  for (std::size_t i = 0; i < kMagicLength; ++i) out.u8(static_cast<std::uint8_t>(kMagic[i]));
  out.u8(0);
  out.u16(static_cast<std::uint16_t>(kCheckpointVersion));
  out.u32(kByteOrderMark);
  out.u8(sizeof(double));
  out.u8(sizeof(BodyId));
  out.u8(kDoublesPerBurgers);
  out.u8(0);
  out.u64(payload);
  out.u64(0);
  SUBGRADE_ASSERT(out.written() == kHeaderSize, "checkpoint header size");
  out.beginPayload();

  out.section("META", meta);
  out.str(c.label);
  out.str(c.config_fingerprint);

  out.section("TIME", time);
  out.f64(w.time);
  out.i64(static_cast<std::int64_t>(w.steps));
  out.u8(w.started ? 1 : 0);
  out.f64(w.dt);

  out.section("BODY", body);
  out.u64(w.bodies.size());
  for (const world::BodyState& b : w.bodies) {
    out.u8(b.kind);
    out.f64(b.radius);
    out.vec(b.position);
    out.f64(b.orientation.w());
    out.f64(b.orientation.x());
    out.f64(b.orientation.y());
    out.f64(b.orientation.z());
    out.vec(b.velocity_half);
    out.vec(b.acceleration);
    out.vec(b.angular_velocity_half);
    out.vec(b.angular_acceleration);
    out.vec(b.persistent_force);
    out.vec(b.dof_linear);
    out.vec(b.dof_angular);
  }

  out.section("PAIR", pair);
  out.u64(w.pairs.size());
  for (const world::PairState& p : w.pairs) {
    out.i32(p.a);
    out.i32(p.b);
    out.vec(p.history.tangential_force);
    out.vec(p.history.rolling_moment);
    out.f64(p.history.twisting_moment);
    out.vec(p.normal);
  }

  out.section("SUPP", supp);
  out.u64(c.support_reference.size());
  for (std::size_t i = 0; i < c.support_reference.size(); ++i) {
    out.vec(c.support_reference[i]);
    for (const rheology::BurgersState& s : c.support_states[i]) {
      out.f64(s.s);
      out.f64(s.z);
      out.f64(s.u_prev);
    }
  }

  out.section("SCAL", scal);
  out.u64(c.scalars.size());
  for (const auto& [name, value] : c.scalars) {
    out.str(name);
    out.f64(value);
  }

  out.section("ARRY", arry);
  out.u64(c.arrays.size());
  for (const auto& [name, values] : c.arrays) {
    out.str(name);
    out.u64(values.size());
    for (const double v : values) out.f64(v);
  }
  SUBGRADE_ASSERT(out.written() == kHeaderSize + payload, "checkpoint payload size");
  out.commit();
}

Checkpoint readCheckpoint(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec))
    throw IoError("cannot read checkpoint " + file.string() + ": no such file");
  if (!std::filesystem::is_regular_file(file, ec))
    throw IoError("cannot read checkpoint " + file.string() + ": not a regular file");
  std::FILE* f = std::fopen(file.c_str(), "rb");
  if (!f) throw IoError("cannot read checkpoint " + file.string() + ": " + std::strerror(errno));
  const FileCloser closer{f};
  const long end = std::fseek(f, 0, SEEK_END) == 0 ? std::ftell(f) : -1;
  if (end < 0)
    throw IoError("cannot read checkpoint " + file.string() + ": " + std::strerror(errno));
  const std::size_t size = static_cast<std::size_t>(end);
  CheckpointSource in(file, f, size);

  // Header. Magic first: a file that is not a checkpoint should say so, not "truncated".
  unsigned char magic[kMagicLength + 1];
  const std::size_t magic_seen = std::min(size, sizeof magic);
  in.seek(0);
  for (std::size_t i = 0; i < magic_seen; ++i) magic[i] = in.u8("magic");
  if (std::memcmp(magic, kMagic, magic_seen) != 0)  // includes the NUL at byte 13
    in.bad("not a subgrade checkpoint (wrong magic: the file does not start with \"" +
           std::string(kMagic) + "\")");
  if (size < kHeaderSize)
    in.bad("truncated at byte " + std::to_string(size) + ": the header needs " +
           std::to_string(kHeaderSize) + " bytes");
  const std::uint8_t v_lo = in.u8("version"), v_hi = in.u8("version");
  const int version = v_lo | (v_hi << 8);
  if (version != 1 && version != kCheckpointVersion)
    in.bad("unsupported format version " + std::to_string(version) + " (this build reads 1 and " +
           std::to_string(kCheckpointVersion) + ")");
  std::uint32_t bom = 0;
  for (int i = 0; i < 4; ++i)
    bom |= static_cast<std::uint32_t>(in.u8("byte-order mark")) << (8 * i);
  if (bom != kByteOrderMark)
    in.bad("byte-order mark " + hex(bom) + ", expected " + hex(kByteOrderMark) +
           " (a file of another byte order or a damaged header)");
  const unsigned size_double = in.u8("sizes"), size_id = in.u8("sizes"), burgers = in.u8("sizes"),
                 reserved = in.u8("sizes");
  if (size_double != sizeof(double) || size_id != sizeof(BodyId) || burgers != kDoublesPerBurgers ||
      reserved != 0)
    in.bad("recorded sizes (double " + std::to_string(size_double) + ", body id " +
           std::to_string(size_id) + ", Burgers state " + std::to_string(burgers) + ", reserved " +
           std::to_string(reserved) + ") differ from this build's (8, 4, 3, 0)");
  const std::uint64_t payload = in.u64("payload length");
  const std::uint64_t stored_hash = in.u64("checksum");
  if (payload > size - kHeaderSize)
    in.bad("truncated at byte " + std::to_string(size) + ": the header declares " +
           std::to_string(payload) + " payload bytes, i.e. a file of " +
           (payload > std::numeric_limits<std::uint64_t>::max() - kHeaderSize
                ? std::string("more than 2^64")
                : std::to_string(payload + kHeaderSize)) +
           " bytes");
  if (payload < size - kHeaderSize)
    in.bad(std::to_string(size - kHeaderSize - payload) +
           " unexpected bytes after the end of the checkpoint at byte " +
           std::to_string(kHeaderSize + payload));
  SUBGRADE_ASSERT(in.pos() == kHeaderSize, "checkpoint header size");
  const std::uint64_t hash = in.hashToEnd();
  if (hash != stored_hash)
    in.bad("checksum mismatch: the file is damaged (stored " + hex(stored_hash) + ", computed " +
           hex(hash) + ")");

  // Payload, second pass.
  in.seek(kHeaderSize);
  Checkpoint c;
  in.beginSection("META");
  c.label = in.str("label");
  c.config_fingerprint = in.str("config_fingerprint");
  in.endSection("META");

  world::WorldState& w = c.world;
  in.beginSection("TIME");
  w.time = in.f64("time");
  const std::int64_t steps = in.i64("steps");
  if (steps < std::numeric_limits<long>::min() || steps > std::numeric_limits<long>::max())
    in.bad("steps " + std::to_string(steps) + " does not fit this build's long");
  w.steps = static_cast<long>(steps);
  const std::size_t started_at = in.pos();
  const std::uint8_t started = in.u8("started");
  if (started > 1)
    in.bad("started flag at byte " + std::to_string(started_at) + " is " + std::to_string(started) +
           ", must be 0 or 1");
  w.started = started == 1;
  w.dt = in.f64("dt");
  in.endSection("TIME");

  in.beginSection("BODY");
  w.bodies.resize(in.count(kBodyRecord, "body"));
  for (world::BodyState& b : w.bodies) {
    b.kind = in.u8("body");
    b.radius = in.f64("body");
    in.vec(b.position, "body");
    b.orientation.w() = in.f64("body");
    b.orientation.x() = in.f64("body");
    b.orientation.y() = in.f64("body");
    b.orientation.z() = in.f64("body");
    in.vec(b.velocity_half, "body");
    in.vec(b.acceleration, "body");
    in.vec(b.angular_velocity_half, "body");
    in.vec(b.angular_acceleration, "body");
    in.vec(b.persistent_force, "body");
    in.vec(b.dof_linear, "body");
    in.vec(b.dof_angular, "body");
  }
  in.endSection("BODY");

  in.beginSection("PAIR");
  w.pairs.resize(in.count(kPairRecord, "pair"));
  for (world::PairState& p : w.pairs) {
    p.a = in.i32("pair");
    p.b = in.i32("pair");
    in.vec(p.history.tangential_force, "pair");
    in.vec(p.history.rolling_moment, "pair");
    p.history.twisting_moment = in.f64("pair");
    in.vec(p.normal, "pair");
  }
  in.endSection("PAIR");

  in.beginSection("SUPP");
  const std::size_t n_support = in.count(kSupportRecord, "support");
  c.support_reference.resize(n_support);
  c.support_states.resize(n_support);
  for (std::size_t i = 0; i < n_support; ++i) {
    in.vec(c.support_reference[i], "support");
    for (rheology::BurgersState& st : c.support_states[i]) {
      st.s = in.f64("support");
      st.z = in.f64("support");
      st.u_prev = in.f64("support");
    }
  }
  in.endSection("SUPP");

  in.beginSection("SCAL");
  // Smallest record: an empty name (8 bytes) and the value (8 bytes).
  c.scalars.resize(in.count(16, "scalar"));
  for (auto& [name, value] : c.scalars) {
    name = in.str("scalar name");
    value = in.f64("scalar value");
  }
  in.endSection("SCAL");

  if (version == 1) {
    releaseHoldScalarsToArray(c);
  } else {
    in.beginSection("ARRY");
    // Smallest record: an empty name (8 bytes) and the length (8 bytes).
    c.arrays.resize(in.count(16, "array"));
    for (auto& [name, values] : c.arrays) {
      name = in.str("array name");
      values.resize(in.count(8, "array length"));
      for (double& v : values) v = in.f64("array value");
    }
    in.endSection("ARRY");
  }
  in.expectEnd();
  return c;
}

const std::vector<double>* findArray(const Checkpoint& c, std::string_view name) {
  for (const auto& [n, v] : c.arrays)
    if (n == name) return &v;
  return nullptr;
}

std::optional<double> findScalar(const Checkpoint& c, std::string_view name) {
  for (const auto& [n, v] : c.scalars)
    if (n == name) return v;
  return std::nullopt;
}

ScalarTable::ScalarTable(const Checkpoint& c) {
  m_values.reserve(c.scalars.size());
  for (const auto& [n, v] : c.scalars)
    m_values.emplace(n, v);  // keeps the first of a repeated name
}

std::optional<double> ScalarTable::find(std::string_view name) const {
  const auto it = m_values.find(name);
  if (it == m_values.end()) return std::nullopt;
  return it->second;
}

}  // namespace subgrade::io
