#include "io/checkpoint.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace {

using subgrade::InputError;
using subgrade::IoError;
using subgrade::Quat;
using subgrade::Vec3;
using subgrade::io::Checkpoint;
using subgrade::io::readCheckpoint;
using subgrade::io::writeCheckpoint;
namespace fs = std::filesystem;

fs::path tempPath(const std::string& name) {
  return fs::temp_directory_path() / ("subgrade_checkpoint_test_" + name);
}

std::string readBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
void writeBytes(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
}

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }
double fromBits(std::uint64_t b) { return std::bit_cast<double>(b); }

// Doubles a value-based comparison would get wrong: NaNs with payloads (quiet, signalling,
// negative), -0.0, infinities, a subnormal, and the largest finite value.
const double kOdd[] = {
    fromBits(0x7FF8DEADBEEF0001ull),           fromBits(0x7FF0000000000001ull),
    fromBits(0xFFF8000000000123ull),           -0.0,
    std::numeric_limits<double>::infinity(),   -std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::max()};
constexpr std::size_t kOddCount = sizeof kOdd / sizeof kOdd[0];

// Deterministic, all-distinct doubles with the odd values mixed in.
struct Filler {
  std::size_t n = 0;
  double next() {
    ++n;
    return n % 7 == 0 ? kOdd[(n / 7) % kOddCount]
                      : 1.0 / static_cast<double>(n) - 0.37 * static_cast<double>(n % 5);
  }
  Vec3 vec() {
    const double x = next(), y = next(), z = next();
    return {x, y, z};
  }
};

Checkpoint makeCheckpoint(std::size_t bodies, std::size_t pairs, std::size_t supports) {
  Filler f;
  Checkpoint c;
  c.label = "settled";
  c.config_fingerprint =
      std::string("sha-like\0fingerprint\xff", 22);  // NUL and high bytes survive
  c.world.time = 2.0 + 1e-12;
  c.world.steps = 200001;
  c.world.started = true;
  c.world.dt = 1.0e-5;
  for (std::size_t i = 0; i < bodies; ++i) {
    subgrade::world::BodyState b;
    b.kind = static_cast<std::uint8_t>(i % 3);
    b.radius = f.next();
    b.position = f.vec();
    // Not normalised on purpose: the file must not renormalise.
    b.orientation = Quat(f.next(), f.next(), f.next(), f.next());
    b.velocity_half = f.vec();
    b.acceleration = f.vec();
    b.angular_velocity_half = f.vec();
    b.angular_acceleration = f.vec();
    b.persistent_force = f.vec();
    b.dof_linear = f.vec();
    b.dof_angular = f.vec();
    c.world.bodies.push_back(b);
  }
  for (std::size_t i = 0; i < pairs; ++i) {
    subgrade::world::PairState p;
    p.a = static_cast<subgrade::BodyId>(i / 3);
    p.b = i % 4 == 0 ? static_cast<subgrade::BodyId>(-7 - static_cast<int>(i))
                     : static_cast<subgrade::BodyId>(i + 1000000);
    p.history.tangential_force = f.vec();
    p.history.rolling_moment = f.vec();
    p.history.twisting_moment = f.next();
    p.normal = f.vec();
    c.world.pairs.push_back(p);
  }
  for (std::size_t i = 0; i < supports; ++i) {
    c.support_reference.push_back(f.vec());
    std::array<subgrade::rheology::BurgersState, 3> s;
    for (auto& axis : s) axis = {f.next(), f.next(), f.next()};
    c.support_states.push_back(s);
  }
  c.scalars = {{"load_start_time", 2.0},
               {"plate_reference_z", f.next()},
               {"nan", kOdd[0]},
               {"negative_zero", -0.0}};
  c.arrays = {{"release_hold", {f.next(), kOdd[0], f.next(), -0.0}}, {"empty", {}}};
  return c;
}

void expectBitwise(const Vec3& a, const Vec3& b, const std::string& what) {
  for (int k = 0; k < 3; ++k) EXPECT_EQ(bits(a[k]), bits(b[k])) << what << "[" << k << "]";
}

void expectBitwiseEqual(const Checkpoint& a, const Checkpoint& b) {
  EXPECT_EQ(a.label, b.label);
  EXPECT_EQ(a.config_fingerprint, b.config_fingerprint);
  EXPECT_EQ(bits(a.world.time), bits(b.world.time));
  EXPECT_EQ(a.world.steps, b.world.steps);
  EXPECT_EQ(a.world.started, b.world.started);
  EXPECT_EQ(bits(a.world.dt), bits(b.world.dt));
  ASSERT_EQ(a.world.bodies.size(), b.world.bodies.size());
  for (std::size_t i = 0; i < a.world.bodies.size(); ++i) {
    const auto &x = a.world.bodies[i], &y = b.world.bodies[i];
    const std::string at = "body " + std::to_string(i) + " ";
    EXPECT_EQ(x.kind, y.kind) << at;
    EXPECT_EQ(bits(x.radius), bits(y.radius)) << at;
    expectBitwise(x.position, y.position, at + "position");
    for (int k = 0; k < 4; ++k)
      EXPECT_EQ(bits(x.orientation.coeffs()[k]), bits(y.orientation.coeffs()[k])) << at << "q" << k;
    expectBitwise(x.velocity_half, y.velocity_half, at + "velocity_half");
    expectBitwise(x.acceleration, y.acceleration, at + "acceleration");
    expectBitwise(x.angular_velocity_half, y.angular_velocity_half, at + "angular_velocity_half");
    expectBitwise(x.angular_acceleration, y.angular_acceleration, at + "angular_acceleration");
    expectBitwise(x.persistent_force, y.persistent_force, at + "persistent_force");
    expectBitwise(x.dof_linear, y.dof_linear, at + "dof_linear");
    expectBitwise(x.dof_angular, y.dof_angular, at + "dof_angular");
  }
  ASSERT_EQ(a.world.pairs.size(), b.world.pairs.size());
  for (std::size_t i = 0; i < a.world.pairs.size(); ++i) {
    const auto &x = a.world.pairs[i], &y = b.world.pairs[i];
    const std::string at = "pair " + std::to_string(i) + " ";
    EXPECT_EQ(x.a, y.a) << at;
    EXPECT_EQ(x.b, y.b) << at;
    expectBitwise(x.history.tangential_force, y.history.tangential_force, at + "tangential");
    expectBitwise(x.history.rolling_moment, y.history.rolling_moment, at + "rolling");
    EXPECT_EQ(bits(x.history.twisting_moment), bits(y.history.twisting_moment)) << at;
    expectBitwise(x.normal, y.normal, at + "normal");
  }
  ASSERT_EQ(a.support_reference.size(), b.support_reference.size());
  ASSERT_EQ(a.support_states.size(), b.support_states.size());
  for (std::size_t i = 0; i < a.support_reference.size(); ++i) {
    expectBitwise(a.support_reference[i], b.support_reference[i], "support " + std::to_string(i));
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_EQ(bits(a.support_states[i][k].s), bits(b.support_states[i][k].s));
      EXPECT_EQ(bits(a.support_states[i][k].z), bits(b.support_states[i][k].z));
      EXPECT_EQ(bits(a.support_states[i][k].u_prev), bits(b.support_states[i][k].u_prev));
    }
  }
  ASSERT_EQ(a.scalars.size(), b.scalars.size());
  for (std::size_t i = 0; i < a.scalars.size(); ++i) {
    EXPECT_EQ(a.scalars[i].first, b.scalars[i].first);
    EXPECT_EQ(bits(a.scalars[i].second), bits(b.scalars[i].second)) << a.scalars[i].first;
  }
  ASSERT_EQ(a.arrays.size(), b.arrays.size());
  for (std::size_t i = 0; i < a.arrays.size(); ++i) {
    EXPECT_EQ(a.arrays[i].first, b.arrays[i].first);
    ASSERT_EQ(a.arrays[i].second.size(), b.arrays[i].second.size()) << a.arrays[i].first;
    for (std::size_t k = 0; k < a.arrays[i].second.size(); ++k)
      EXPECT_EQ(bits(a.arrays[i].second[k]), bits(b.arrays[i].second[k]))
          << a.arrays[i].first << "[" << k << "]";
  }
}

// Reference FNV-1a 64 (independent of the one in the library), to forge consistent checksums.
std::uint64_t fnv1a(const std::string& s, std::size_t from) {
  std::uint64_t h = 14695981039346656037ull;
  for (std::size_t i = from; i < s.size(); ++i) {
    h ^= static_cast<unsigned char>(s[i]);
    h *= 1099511628211ull;
  }
  return h;
}
void putU64(std::string& s, std::size_t at, std::uint64_t v) {
  for (int k = 0; k < 8; ++k)
    s[at + static_cast<std::size_t>(k)] = static_cast<char>((v >> (8 * k)) & 0xFF);
}
std::uint64_t getU64(const std::string& s, std::size_t at) {
  std::uint64_t v = 0;
  for (int k = 7; k >= 0; --k)
    v = (v << 8) | static_cast<unsigned char>(s[at + static_cast<std::size_t>(k)]);
  return v;
}

std::string inputErrorOf(const fs::path& p) {
  try {
    readCheckpoint(p);
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("other exception: ") + e.what();
  }
  return "no error";
}

TEST(FnvReference, MatchesThePublishedTestVector) {
  // FNV-1a 64 of "a" is 0xaf63dc4c8601ec8c (Fowler/Noll/Vo test suite); validates the forger.
  EXPECT_EQ(fnv1a("a", 0), 0xaf63dc4c8601ec8cull);
}

TEST(Checkpoint, RoundTripIsBitwiseForEveryField) {
  const fs::path p = tempPath("roundtrip.ckpt");
  const Checkpoint c = makeCheckpoint(37, 101, 9);
  writeCheckpoint(p, c);
  expectBitwiseEqual(c, readCheckpoint(p));
  // The odd values really are in there (the filler puts one every 7th double).
  EXPECT_EQ(bits(c.scalars[2].second), 0x7FF8DEADBEEF0001ull);
  fs::remove(p);
}

TEST(Checkpoint, EmptyStateRoundTrips) {
  const fs::path p = tempPath("empty.ckpt");
  Checkpoint c;
  writeCheckpoint(p, c);
  expectBitwiseEqual(c, readCheckpoint(p));
  fs::remove(p);
}

TEST(Checkpoint, FileLayoutIsTheDocumentedOne) {
  const fs::path p = tempPath("layout.ckpt");
  const Checkpoint c = makeCheckpoint(5, 7, 3);
  writeCheckpoint(p, c);
  const std::string s = readBytes(p);
  EXPECT_EQ(s.substr(0, 14), std::string("SUBGRADE-CKPT\0", 14));
  EXPECT_EQ(static_cast<unsigned char>(s[14]) | (static_cast<unsigned char>(s[15]) << 8),
            subgrade::io::kCheckpointVersion);
  EXPECT_EQ(s.substr(16, 4), "\x04\x03\x02\x01");  // byte-order mark 0x01020304, little-endian
  EXPECT_EQ(s.substr(20, 4), std::string("\x08\x04\x03\x00", 4));
  // Sizes from the documented records: 7 section heads of 12 bytes, strings as u64 + bytes.
  std::size_t scal = 8;
  for (const auto& [name, v] : c.scalars) scal += 8 + name.size() + 8;
  std::size_t arry = 8;
  for (const auto& [name, v] : c.arrays) arry += 8 + name.size() + 8 + 8 * v.size();
  const std::size_t payload = 7 * 12 + (8 + c.label.size() + 8 + c.config_fingerprint.size()) + 25 +
                              (8 + 5 * 233) + (8 + 7 * 88) + (8 + 3 * 96) + scal + arry;
  EXPECT_EQ(getU64(s, 24), payload);
  EXPECT_EQ(s.size(), 40 + payload);
  EXPECT_EQ(getU64(s, 32), fnv1a(s, 40));
  EXPECT_EQ(s.substr(40, 4), "META");
  // The first body's radius follows its kind byte, little-endian, bit for bit.
  const std::size_t body = s.find("BODY");
  ASSERT_NE(body, std::string::npos);
  EXPECT_EQ(getU64(s, body + 12), 5u);
  EXPECT_EQ(getU64(s, body + 12 + 8 + 1), bits(c.world.bodies[0].radius));
  // The arrays close the file: count, then name, length and doubles of each.
  const std::size_t arrays = s.size() - arry - 12;
  EXPECT_EQ(s.substr(arrays, 4), "ARRY");
  EXPECT_EQ(getU64(s, arrays + 4), arry);
  EXPECT_EQ(getU64(s, arrays + 12), 2u);
  EXPECT_EQ(s.substr(arrays + 28, 12), "release_hold");
  EXPECT_EQ(getU64(s, arrays + 40), 4u);
  EXPECT_EQ(getU64(s, arrays + 48 + 8), bits(c.arrays[0].second[1]));
  fs::remove(p);
}

TEST(Checkpoint, EverySingleDamagedByteIsDetected) {
  const fs::path p = tempPath("damaged.ckpt");
  writeCheckpoint(p, makeCheckpoint(2, 2, 1));
  const std::string good = readBytes(p);
  for (std::size_t i = 0; i < good.size(); ++i) {
    std::string bad = good;
    bad[i] = static_cast<char>(bad[i] ^ 0x10);
    writeBytes(p, bad);
    const std::string msg = inputErrorOf(p);
    // An InputError naming the file (not another exception, not silence).
    EXPECT_EQ(msg.rfind("checkpoint " + p.string() + ": ", 0), 0u) << "byte " << i << ": " << msg;
    // Payload bytes (and the stored checksum itself) are caught by the checksum.
    if (i >= 32) {
      EXPECT_NE(msg.find("checksum mismatch: the file is damaged"), std::string::npos)
          << "byte " << i << ": " << msg;
    }
  }
  fs::remove(p);
}

TEST(Checkpoint, EveryTruncationIsDetectedWithItsByteOffset) {
  const fs::path p = tempPath("truncated.ckpt");
  writeCheckpoint(p, makeCheckpoint(2, 2, 1));
  const std::string good = readBytes(p);
  for (std::size_t n = 0; n < good.size(); ++n) {
    writeBytes(p, good.substr(0, n));
    const std::string msg = inputErrorOf(p);
    EXPECT_NE(msg.find("truncated at byte " + std::to_string(n) + ":"), std::string::npos)
        << "length " << n << ": " << msg;
  }
  writeBytes(p, good + "x");
  EXPECT_NE(inputErrorOf(p).find("1 unexpected bytes"), std::string::npos) << inputErrorOf(p);
  fs::remove(p);
}

TEST(Checkpoint, WrongMagicAndUnsupportedVersionAreNamed) {
  const fs::path p = tempPath("magic.ckpt");
  writeCheckpoint(p, makeCheckpoint(1, 1, 1));
  const std::string good = readBytes(p);
  std::string bad = good;
  bad[12] = 'X';
  writeBytes(p, bad);
  EXPECT_NE(inputErrorOf(p).find("wrong magic"), std::string::npos) << inputErrorOf(p);
  writeBytes(p, "x y z r\n0.1 0.2 0.3 0.01\n");  // a packing file given by mistake
  EXPECT_NE(inputErrorOf(p).find("not a subgrade checkpoint"), std::string::npos)
      << inputErrorOf(p);
  bad = good;
  bad[14] = 3;
  writeBytes(p, bad);
  EXPECT_NE(inputErrorOf(p).find("unsupported format version 3 (this build reads 1 and 2)"),
            std::string::npos)
      << inputErrorOf(p);
  fs::remove(p);
}

TEST(Checkpoint, HugeLengthsWithAValidChecksumAreRejectedWithoutAllocating) {
  const fs::path p = tempPath("huge.ckpt");
  writeCheckpoint(p, makeCheckpoint(3, 2, 1));
  const std::string good = readBytes(p);
  const std::size_t body = good.find("BODY");
  ASSERT_NE(body, std::string::npos);
  // (a) A body count of 2^61 (16 EB of records) in an otherwise consistent file.
  std::string bad = good;
  putU64(bad, body + 12, 1ull << 61);
  putU64(bad, 32, fnv1a(bad, 40));
  writeBytes(p, bad);
  std::string msg = inputErrorOf(p);
  EXPECT_NE(msg.find("body count 2305843009213693952"), std::string::npos) << msg;
  EXPECT_NE(msg.find("truncated at byte"), std::string::npos) << msg;
  // (b) A section length beyond the end of the file.
  bad = good;
  putU64(bad, body + 4, ~0ull);
  putU64(bad, 32, fnv1a(bad, 40));
  writeBytes(p, bad);
  msg = inputErrorOf(p);
  EXPECT_NE(msg.find("BODY needs 18446744073709551615 bytes"), std::string::npos) << msg;
  // (c) A label length beyond the end of the file.
  bad = good;
  putU64(bad, 40 + 12, 1ull << 40);
  putU64(bad, 32, fnv1a(bad, 40));
  writeBytes(p, bad);
  msg = inputErrorOf(p);
  EXPECT_NE(msg.find("label needs 1099511627776 bytes"), std::string::npos) << msg;
  // (d) A payload length in the header far beyond the file.
  bad = good;
  putU64(bad, 24, ~0ull);
  writeBytes(p, bad);
  msg = inputErrorOf(p);
  EXPECT_NE(msg.find("truncated at byte " + std::to_string(good.size())), std::string::npos) << msg;
  // (e) An array length of 2^61 doubles.
  const std::size_t arrays = good.rfind("ARRY");
  ASSERT_NE(arrays, std::string::npos);
  bad = good;
  putU64(bad, arrays + 12 + 8 + 8 + 12, 1ull << 61);  // after the count and the name "release_hold"
  putU64(bad, 32, fnv1a(bad, 40));
  writeBytes(p, bad);
  msg = inputErrorOf(p);
  EXPECT_NE(msg.find("array length count 2305843009213693952"), std::string::npos) << msg;
  // (f) An array count beyond the section.
  bad = good;
  putU64(bad, arrays + 12, 1ull << 40);
  putU64(bad, 32, fnv1a(bad, 40));
  writeBytes(p, bad);
  msg = inputErrorOf(p);
  EXPECT_NE(msg.find("array count 1099511627776"), std::string::npos) << msg;
  fs::remove(p);
}

TEST(Checkpoint, ArraysRoundTripBitwise) {
  const fs::path p = tempPath("arrays.ckpt");
  Checkpoint c;
  Filler f;
  std::vector<double> hold(1600);
  for (double& v : hold) v = f.next();
  c.arrays = {{"release_hold", hold},
              {"odd", std::vector<double>(std::begin(kOdd), std::end(kOdd))},
              {"none", {}}};
  c.scalars = {{"release_pending", 0.0}};
  writeCheckpoint(p, c);
  const Checkpoint back = readCheckpoint(p);
  expectBitwiseEqual(c, back);
  const std::vector<double>* found = subgrade::io::findArray(back, subgrade::io::kReleaseHoldArray);
  ASSERT_NE(found, nullptr);
  EXPECT_EQ(found->size(), 1600u);
  EXPECT_EQ(subgrade::io::findArray(back, "no_such_array"), nullptr);
  fs::remove(p);
}

TEST(Checkpoint, DamagedOrTruncatedArraySectionIsRefused) {
  const fs::path p = tempPath("bad_arrays.ckpt");
  Checkpoint c;
  c.arrays = {{"release_hold", {1.0, 2.0, 3.0}}};
  writeCheckpoint(p, c);
  const std::string good = readBytes(p);
  const std::size_t arrays = good.rfind("ARRY");
  ASSERT_NE(arrays, std::string::npos);
  // A length one double too long, in a file otherwise consistent (checksum and sizes forged).
  std::string bad = good;
  putU64(bad, arrays + 12 + 8 + 8 + 12, 4);
  putU64(bad, 32, fnv1a(bad, 40));
  writeBytes(p, bad);
  std::string msg = inputErrorOf(p);
  EXPECT_NE(msg.find("truncated at byte"), std::string::npos) << msg;
  EXPECT_NE(msg.find("array length count 4"), std::string::npos) << msg;
  // One double too short: the section has bytes left over.
  bad = good;
  putU64(bad, arrays + 12 + 8 + 8 + 12, 2);
  putU64(bad, 32, fnv1a(bad, 40));
  writeBytes(p, bad);
  msg = inputErrorOf(p);
  EXPECT_NE(msg.find("section ARRY has 8 unexpected bytes"), std::string::npos) << msg;
  // The section cut short (the file's last double dropped, sizes forged to match).
  bad = good.substr(0, good.size() - 8);
  putU64(bad, arrays + 4, getU64(good, arrays + 4) - 8);
  putU64(bad, 24, getU64(good, 24) - 8);
  putU64(bad, 32, fnv1a(bad, 40));
  writeBytes(p, bad);
  msg = inputErrorOf(p);
  EXPECT_NE(msg.find("truncated at byte"), std::string::npos) << msg;
  // A version 2 file without its ARRY section.
  bad = good.substr(0, arrays);
  putU64(bad, 24, arrays - 40);
  putU64(bad, 32, fnv1a(bad, 40));
  writeBytes(p, bad);
  msg = inputErrorOf(p);
  EXPECT_NE(msg.find("ARRY"), std::string::npos) << msg;
  // Bad names are refused at writing, nothing written.
  fs::remove(p);
  Checkpoint twice;
  twice.arrays = {{"a", {1.0}}, {"a", {}}, {"", {}}};
  try {
    writeCheckpoint(p, twice);
    ADD_FAILURE() << "repeated and empty array names were written";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("arrays[1] \"a\": name used twice"), std::string::npos) << what;
    EXPECT_NE(what.find("arrays[2]: the name is empty"), std::string::npos) << what;
  }
  EXPECT_FALSE(fs::exists(p));
}

// A version 1 file of a checkpoint: the same bytes without the ARRY section (which must hold no
// arrays), version 1 in the header, the payload length and checksum to match.
std::string asVersion1(const std::string& v2) {
  const std::size_t arrays = v2.rfind("ARRY");
  EXPECT_EQ(arrays, v2.size() - 20);  // head and a zero count
  std::string v1 = v2.substr(0, arrays);
  v1[14] = 1;
  v1[15] = 0;
  putU64(v1, 24, v1.size() - 40);
  putU64(v1, 32, fnv1a(v1, 40));
  return v1;
}

TEST(Checkpoint, Version1FileIsReadWithItsReleaseHoldAsAnArray) {
  const fs::path p = tempPath("version1.ckpt");
  Checkpoint c = makeCheckpoint(3, 4, 2);
  c.arrays.clear();
  const double hold[] = {kOdd[2], 1.25, -0.0};
  c.scalars.emplace_back("release_pending", 0.0);
  // Version 1 wrote them in tile order; any order converts.
  c.scalars.emplace_back("release_hold_1", hold[1]);
  c.scalars.emplace_back("release_hold_0", hold[0]);
  c.scalars.emplace_back("release_hold_2", hold[2]);
  c.scalars.emplace_back("din_readings", 0.0);
  writeCheckpoint(p, c);
  writeBytes(p, asVersion1(readBytes(p)));
  const Checkpoint back = readCheckpoint(p);
  Checkpoint expected = c;
  std::erase_if(expected.scalars,
                [](const auto& s) { return s.first.rfind("release_hold_", 0) == 0; });
  expected.arrays = {{"release_hold", {hold[0], hold[1], hold[2]}}};
  expectBitwiseEqual(expected, back);
  ASSERT_EQ(back.scalars.size(), c.scalars.size() - 3);
  EXPECT_EQ(back.scalars[back.scalars.size() - 2].first, "release_pending");

  // Not the names 0..n-1 (a gap, a leading zero): they stay scalars, and no array is made.
  Checkpoint gap;
  gap.scalars = {{"release_hold_0", 1.0}, {"release_hold_2", 2.0}, {"release_hold_01", 3.0}};
  writeCheckpoint(p, gap);
  writeBytes(p, asVersion1(readBytes(p)));
  expectBitwiseEqual(gap, readCheckpoint(p));
  // A version 1 file of no release hold reads as it was.
  const Checkpoint plain = makeCheckpoint(1, 1, 0);
  Checkpoint no_arrays = plain;
  no_arrays.arrays.clear();
  writeCheckpoint(p, no_arrays);
  writeBytes(p, asVersion1(readBytes(p)));
  expectBitwiseEqual(no_arrays, readCheckpoint(p));
  fs::remove(p);
}

TEST(Checkpoint, MissingFileIsAnIoErrorNamingThePath) {
  const fs::path p = tempPath("does_not_exist.ckpt");
  fs::remove(p);
  try {
    readCheckpoint(p);
    FAIL() << "no IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
  }
  EXPECT_THROW(readCheckpoint(fs::temp_directory_path()), IoError);  // a directory
}

TEST(Checkpoint, FailingWriteLeavesNoFile) {
  const fs::path p = tempPath("no_such_dir") / "state.ckpt";
  EXPECT_THROW(writeCheckpoint(p, makeCheckpoint(2, 2, 2)), IoError);
  EXPECT_FALSE(fs::exists(p));
  EXPECT_FALSE(fs::exists(fs::path(p).concat(".partial")));
}

TEST(Checkpoint, InvalidCheckpointIsRejectedAndTheOldFileIsKept) {
  const fs::path p = tempPath("keep.ckpt");
  writeCheckpoint(p, makeCheckpoint(2, 2, 2));
  Checkpoint bad = makeCheckpoint(1, 1, 1);
  bad.label = "newer";
  bad.support_states.pop_back();
  bad.scalars.push_back({"load_start_time", 3.0});
  bad.scalars.push_back({"", 3.0});
  try {
    writeCheckpoint(p, bad);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems().size(), 3u) << e.what();
  }
  EXPECT_EQ(readCheckpoint(p).label, "settled");
  EXPECT_FALSE(fs::exists(fs::path(p).concat(".partial")));
  fs::remove(p);
}

TEST(Checkpoint, RewritingReplacesTheFileWhole) {
  const fs::path p = tempPath("rewrite.ckpt");
  writeCheckpoint(p, makeCheckpoint(50, 50, 5));
  Checkpoint smaller = makeCheckpoint(1, 0, 0);
  smaller.label = "fixed";
  writeCheckpoint(p, smaller);
  expectBitwiseEqual(smaller, readCheckpoint(p));  // no tail of the larger file survives
  fs::remove(p);
}

TEST(Checkpoint, FindScalarLooksUpByName) {
  const Checkpoint c = makeCheckpoint(0, 0, 0);
  ASSERT_TRUE(subgrade::io::findScalar(c, "load_start_time").has_value());
  EXPECT_EQ(*subgrade::io::findScalar(c, "load_start_time"), 2.0);
  EXPECT_FALSE(subgrade::io::findScalar(c, "no_such_value").has_value());
}

TEST(Checkpoint, ScalarTableFindsEveryNameAsFindScalarDoes) {
  subgrade::io::Checkpoint c;
  for (int k = 0; k < 1600; ++k)
    c.scalars.emplace_back("release_hold_" + std::to_string(k), 0.5 * k - 3.0);
  c.scalars.emplace_back("release_hold_7",
                         99.0);  // a repeat (not written by writeCheckpoint): first wins
  const subgrade::io::ScalarTable table(c);
  for (int k = 0; k < 1600; k += 37) {
    const std::string name = "release_hold_" + std::to_string(k);
    ASSERT_TRUE(table.find(name).has_value()) << name;
    EXPECT_EQ(*table.find(name), 0.5 * k - 3.0) << name;
    EXPECT_EQ(*table.find(name), *subgrade::io::findScalar(c, name)) << name;
  }
  EXPECT_EQ(*table.find("release_hold_7"), 0.5 * 7 - 3.0);
  EXPECT_FALSE(table.find("release_hold_1600").has_value());
  EXPECT_FALSE(table.find("").has_value());
}

}  // namespace
