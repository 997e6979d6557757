#pragma once
/// Child processes and locks of the sweep commands: spawning plate-load or GNU parallel, waiting
/// with SIGINT/SIGTERM passed on, whole-file locks (flock) and shell quoting.
#include <filesystem>
#include <string>
#include <vector>

namespace subgrade::apps {

/// This executable's absolute path (/proc/self/exe).
std::filesystem::path selfExecutable();

/// The full path of a program found in PATH, or an empty path.
std::filesystem::path findInPath(const std::string& program);

/// Runs argv[0] (looked up in PATH) with `argv` and waits for it. With `log` non-empty its
/// stdout and stderr are appended to that file and its stdin is /dev/null; otherwise it inherits
/// them. SIGINT and SIGTERM received while waiting are passed on to the child (plate-load then
/// stops with a checkpoint). Returns its exit status, 128 + N when killed by signal N; throws
/// IoError when it cannot be started.
int runAndWait(const std::vector<std::string>& argv, const std::filesystem::path& log = {});

/// An exclusive flock on a file (created if absent), held until destruction; blocks until free.
class FileLock {
 public:
  explicit FileLock(const std::filesystem::path& file);  ///< throws IoError naming the file
  ~FileLock();
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  int m_fd = -1;
};

/// Appends one line to a file (created if absent); throws IoError naming it.
void appendLine(const std::filesystem::path& file, const std::string& line);

/// A word for sh: unchanged when it holds only safe characters, else in single quotes.
std::string shellQuote(const std::string& word);

/// The words joined by spaces, each shellQuote'd.
std::string shellLine(const std::vector<std::string>& words);

}  // namespace subgrade::apps
