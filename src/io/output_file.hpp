#pragma once
/// Output files that appear whole or not at all: written to a temporary name beside the target
/// and renamed on commit(), so a failed run leaves no partial output.
#include <cstdio>
#include <filesystem>
#include <string>

namespace subgrade::io {

class OutputFile {
 public:
  /// Opens `<path>.partial` for writing; throws IoError naming the path on failure.
  explicit OutputFile(std::filesystem::path path);
  ~OutputFile();  ///< removes the temporary file unless committed
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  std::FILE* get() { return m_file; }
  /// printf-style write; throws IoError on failure.
  void printf(const char* fmt, ...) __attribute__((format(printf, 2, 3)));
  /// Flushes, closes and renames to the final path; throws IoError on failure.
  void commit();

 private:
  std::filesystem::path m_path, m_tmp;
  std::FILE* m_file = nullptr;
  bool m_committed = false;
};

/// Creates a directory (and parents); throws IoError naming it on failure.
void makeDirectories(const std::filesystem::path& dir);

}  // namespace subgrade::io
