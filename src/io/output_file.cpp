#include "io/output_file.hpp"

#include <cerrno>
#include <cstdarg>
#include <cstring>

#include "core/error.hpp"

namespace subgrade::io {

OutputFile::OutputFile(std::filesystem::path path) : m_path(std::move(path)) {
  m_tmp = m_path;
  m_tmp += ".partial";
  m_file = std::fopen(m_tmp.c_str(), "w");
  if (!m_file) throw IoError("cannot write " + m_tmp.string() + ": " + std::strerror(errno));
}

OutputFile::~OutputFile() {
  if (m_file) std::fclose(m_file);
  if (!m_committed) {
    std::error_code ec;
    std::filesystem::remove(m_tmp, ec);
  }
}

void OutputFile::printf(const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  const int r = std::vfprintf(m_file, fmt, ap);
  va_end(ap);
  if (r < 0) throw IoError("cannot write " + m_tmp.string() + ": " + std::strerror(errno));
}

void OutputFile::commit() {
  const bool ok = std::fflush(m_file) == 0 && std::ferror(m_file) == 0;
  const int close_rc = std::fclose(m_file);
  m_file = nullptr;
  if (!ok || close_rc != 0)
    throw IoError("cannot write " + m_tmp.string() + ": " + std::strerror(errno));
  std::error_code ec;
  std::filesystem::rename(m_tmp, m_path, ec);
  if (ec)
    throw IoError("cannot rename " + m_tmp.string() + " to " + m_path.string() + ": " +
                  ec.message());
  m_committed = true;
}

void makeDirectories(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IoError("cannot create directory " + dir.string() + ": " + ec.message());
}

}  // namespace subgrade::io
