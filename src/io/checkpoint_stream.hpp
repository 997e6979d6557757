#pragma once
/// The byte streams of checkpoint files (io/checkpoint.hpp): a writer that hashes what it
/// flushes and a bounds-checked reader, both through fixed buffers. Internal to checkpoint.cpp.
#include <algorithm>
#include <bit>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/types.hpp"
#include "io/output_file.hpp"

namespace subgrade::io::detail {

/// Offset of the payload hash in the header, patched in by CheckpointSink::commit [bytes].
inline constexpr std::size_t kHashOffset = 32;

inline constexpr std::uint64_t kFnvOffset = 14695981039346656037ull;
inline constexpr std::uint64_t kFnvPrime = 1099511628211ull;

inline std::uint64_t fnv1a(std::uint64_t h, const unsigned char* p, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= kFnvPrime;
  }
  return h;
}

template <class U>
U toLittleEndian(U v) {
  if constexpr (std::endian::native == std::endian::big) {
    if constexpr (sizeof(U) == 8) return __builtin_bswap64(v);
    if constexpr (sizeof(U) == 4) return __builtin_bswap32(v);
    if constexpr (sizeof(U) == 2) return __builtin_bswap16(v);
  }
  return v;
}

// ---------------------------------------------------------------------------------------------
// Writing: the payload streams through a fixed buffer that hashes what it flushes; the hash is
// patched into the header at the end. No allocation proportional to the state.

class CheckpointSink {
 public:
  explicit CheckpointSink(const std::filesystem::path& file) : m_path(file), m_out(file) {}

  void u8(std::uint8_t v) { raw(&v, 1); }
  void u16(std::uint16_t v) { word(v); }
  void u32(std::uint32_t v) { word(v); }
  void u64(std::uint64_t v) { word(v); }
  void i32(std::int32_t v) { word(std::bit_cast<std::uint32_t>(v)); }
  void i64(std::int64_t v) { word(std::bit_cast<std::uint64_t>(v)); }
  // Bit pattern, not value: keeps NaN payloads and the sign of zero.
  void f64(double v) { word(std::bit_cast<std::uint64_t>(v)); }
  void vec(const Vec3& v) {
    f64(v.x());
    f64(v.y());
    f64(v.z());
  }
  void str(const std::string& s) {
    u64(s.size());
    raw(s.data(), s.size());
  }
  void section(const char (&tag)[5], std::size_t length) {
    raw(tag, 4);
    u64(length);
  }
  /// Bytes of payload passed so far (the header counts too: see beginPayload).
  std::size_t written() const { return m_total + m_used; }
  /// Everything written after this call is hashed.
  void beginPayload() {
    flush();
    m_hashing = true;
  }
  /// Flushes, writes the payload hash into the header, renames into place.
  void commit() {
    flush();
    const std::uint64_t h = toLittleEndian(m_hash);
    if (std::fseek(m_out.get(), static_cast<long>(kHashOffset), SEEK_SET) != 0 ||
        std::fwrite(&h, sizeof h, 1, m_out.get()) != 1)
      fail();
    m_out.commit();
  }

 private:
  template <class U>
  void word(U v) {
    const U le = toLittleEndian(v);
    if (m_used + sizeof le > sizeof m_buf) flush();
    std::memcpy(m_buf + m_used, &le, sizeof le);
    m_used += sizeof le;
  }
  void raw(const void* p, std::size_t n) {
    const auto* bytes = static_cast<const unsigned char*>(p);
    while (n > 0) {
      if (m_used == sizeof m_buf) flush();
      const std::size_t k = std::min(n, sizeof m_buf - m_used);
      std::memcpy(m_buf + m_used, bytes, k);
      m_used += k;
      bytes += k;
      n -= k;
    }
  }
  void flush() {
    if (m_used == 0) return;
    if (m_hashing) m_hash = fnv1a(m_hash, m_buf, m_used);
    if (std::fwrite(m_buf, 1, m_used, m_out.get()) != m_used) fail();
    m_total += m_used;
    m_used = 0;
  }
  [[noreturn]] void fail() const {
    throw IoError("cannot write checkpoint " + m_path.string() + ": " + std::strerror(errno));
  }

  std::filesystem::path m_path;
  OutputFile m_out;
  unsigned char m_buf[1 << 18];
  std::size_t m_used = 0, m_total = 0;
  bool m_hashing = false;
  std::uint64_t m_hash = kFnvOffset;
};

// ---------------------------------------------------------------------------------------------
// Reading: the file streams through one fixed buffer, twice: first to verify the checksum, then
// to parse. A cursor with an absolute position and a limit (the end of the current section)
// checks every length against what is left before anything is allocated or copied. (Reading the
// whole file into one buffer instead costs more in page faults than the two passes in copies.)

class CheckpointSource {
 public:
  CheckpointSource(const std::filesystem::path& file, std::FILE* f, std::size_t size)
      : m_file(file),
        m_f(f),
        m_size(size),
        m_limit(size),
        m_buf(std::clamp<std::size_t>(size, 64, std::size_t{1} << 20)) {}

  std::size_t pos() const { return m_base + m_off; }

  /// Positions the cursor at an absolute byte offset.
  void seek(std::size_t at) {
    if (std::fseek(m_f, static_cast<long>(at), SEEK_SET) != 0) readFailed();
    m_base = at;
    m_off = m_len = 0;
  }
  /// FNV-1a of the bytes from the cursor to the end of the file; leaves the cursor at the end.
  std::uint64_t hashToEnd() {
    std::uint64_t h = kFnvOffset;
    while (pos() < m_size) {
      refill(1);
      h = fnv1a(h, m_buf.data() + m_off, m_len - m_off);
      m_off = m_len;
    }
    return h;
  }

  std::uint8_t u8(const char* what) {
    take(1, what);
    return m_buf[m_off++];
  }
  std::int32_t i32(const char* what) {
    return std::bit_cast<std::int32_t>(word<std::uint32_t>(what));
  }
  std::uint64_t u64(const char* what) { return word<std::uint64_t>(what); }
  std::int64_t i64(const char* what) {
    return std::bit_cast<std::int64_t>(word<std::uint64_t>(what));
  }
  // Bit pattern, not value: keeps NaN payloads and the sign of zero.
  double f64(const char* what) { return std::bit_cast<double>(word<std::uint64_t>(what)); }
  void vec(Vec3& v, const char* what) {
    v.x() = f64(what);
    v.y() = f64(what);
    v.z() = f64(what);
  }
  std::string str(const char* what) {
    const std::uint64_t n = u64(what);
    need(n, what);
    std::string s(static_cast<std::size_t>(n), '\0');
    std::size_t done = 0;
    while (done < s.size()) {
      refill(1);
      const std::size_t k = std::min(s.size() - done, m_len - m_off);
      std::memcpy(s.data() + done, m_buf.data() + m_off, k);
      m_off += k;
      done += k;
    }
    return s;
  }
  /// A record count, checked against the bytes left so that a damaged count cannot allocate.
  std::size_t count(std::size_t record_size, const char* what) {
    const std::size_t at = pos();
    const std::uint64_t n = u64(what);
    if (n > left() / record_size)
      bad("truncated at byte " + std::to_string(pos()) + ": " + what + " count " +
          std::to_string(n) + " (read at byte " + std::to_string(at) + ") needs " +
          std::to_string(n) + " x " + std::to_string(record_size) + " bytes, only " +
          std::to_string(left()) + " are left before byte " + std::to_string(m_limit));
    return static_cast<std::size_t>(n);
  }
  /// Checks the section tag and limits the cursor to the section's content.
  void beginSection(const char (&tag)[5]) {
    const std::size_t at = pos();
    char found[4];
    for (char& ch : found) ch = static_cast<char>(u8(tag));
    if (std::memcmp(found, tag, 4) != 0)
      bad("expected section " + std::string(tag) + " at byte " + std::to_string(at) + ", found \"" +
          printable(found) + "\"");
    const std::uint64_t length = u64(tag);
    need(length, tag);
    m_limit = pos() + static_cast<std::size_t>(length);
  }
  /// The section must have been read to its last byte.
  void endSection(const char* tag) {
    if (pos() != m_limit)
      bad("section " + std::string(tag) + " has " + std::to_string(m_limit - pos()) +
          " unexpected bytes at byte " + std::to_string(pos()));
    m_limit = m_size;
  }
  void expectEnd() const {
    if (pos() != m_size)
      bad(std::to_string(m_size - pos()) + " unexpected bytes after the last section at byte " +
          std::to_string(pos()));
  }
  [[noreturn]] void bad(const std::string& problem) const {
    throw InputError({"checkpoint " + m_file.string() + ": " + problem});
  }

 private:
  std::size_t left() const { return m_limit - pos(); }
  void need(std::uint64_t n, const char* what) const {
    if (n > left())
      bad("truncated at byte " + std::to_string(pos()) + ": " + what + " needs " +
          std::to_string(n) + " bytes, only " + std::to_string(left()) + " are left before byte " +
          std::to_string(m_limit));
  }
  void take(std::size_t n, const char* what) {
    need(n, what);
    if (m_len - m_off < n) refill(n);
  }
  // Ensures at least min(n, bytes left in the file) buffered bytes after the cursor.
  void refill(std::size_t n) {
    if (m_len - m_off >= n) return;
    const std::size_t kept = m_len - m_off;
    std::memmove(m_buf.data(), m_buf.data() + m_off, kept);
    m_base += m_off;
    m_off = 0;
    m_len = kept;
    const std::size_t want = std::min(m_buf.size() - kept, m_size - (m_base + kept));
    if (std::fread(m_buf.data() + kept, 1, want, m_f) != want) readFailed();
    m_len += want;
  }
  template <class U>
  U word(const char* what) {
    take(sizeof(U), what);
    U v;
    std::memcpy(&v, m_buf.data() + m_off, sizeof v);
    m_off += sizeof v;
    return toLittleEndian(v);
  }
  [[noreturn]] void readFailed() const {
    throw IoError("cannot read checkpoint " + m_file.string() + ": " +
                  (std::ferror(m_f) ? std::strerror(errno) : "the file changed while being read"));
  }
  static std::string printable(const char (&p)[4]) {
    std::string s;
    for (char ch : p) s += (ch >= 32 && ch < 127) ? ch : '?';
    return s;
  }

  const std::filesystem::path& m_file;
  std::FILE* m_f;
  std::size_t m_size, m_limit;
  std::vector<unsigned char> m_buf;
  std::size_t m_base = 0, m_off = 0, m_len = 0;  // buffer [0, m_len) holds file bytes from m_base
};

}  // namespace subgrade::io::detail
