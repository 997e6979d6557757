#pragma once
/// The exit statuses of every executable, in one table: the mains return these constants,
/// guardedMain maps the error types onto them, and each --help footer lists them.
#include <csignal>
#include <cstdio>
#include <string>

namespace subgrade::apps {

/// The run did what was asked [-].
inline constexpr int kExitSuccess = 0;
/// Bad input (a bad option, a value out of range, a malformed input file): one line per problem,
/// nothing written [-].
inline constexpr int kExitBadInput = 2;
/// A file could not be read or written (IoError); the same status as bad input, so that a script
/// tells "fix the command line or the files" apart from a failed run [-].
inline constexpr int kExitIoFailure = 2;
/// The run failed after its input was accepted: the simulation went unhealthy (a step report that
/// was not ok) or another error was thrown [-].
inline constexpr int kExitFailed = 3;
/// Stopped by signal N (SIGINT, SIGTERM) after writing a checkpoint: 128 + N, the status a shell
/// gives a process killed by N, so that callers need not tell the two apart [-].
inline constexpr int kExitInterruptedBase = 128;
/// A broken invariant (SUBGRADE_ASSERT) aborts the program: never returned, the shell reports
/// 128 + SIGABRT [-].
inline constexpr int kExitInternalError = 128 + SIGABRT;

/// The status after an interruption by `signal` with a checkpoint written [-].
constexpr int exitInterrupted(int signal) { return kExitInterruptedBase + signal; }

/// One line of the --help footers' exit status table.
struct ExitStatusRow {
  int code;                 ///< the status [-]
  const char* meaning;      ///< what it says, one line
  bool interruptible_only;  ///< listed only by an executable that stops on SIGINT/SIGTERM
};

/// Every status an executable can end with, in the order the footers list them.
inline constexpr ExitStatusRow kExitStatusTable[] = {
    {kExitSuccess, "success", false},
    {kExitBadInput, "bad input: one line per problem on stderr, nothing written", false},
    {kExitIoFailure, "a file could not be read or written (the line names it)", false},
    {kExitFailed,
     "the run failed after its input was accepted (the simulation went unhealthy or another error)",
     false},
    {exitInterrupted(SIGINT), "interrupted by SIGINT, checkpoint written (--resume continues)",
     true},
    {exitInterrupted(SIGTERM), "interrupted by SIGTERM, checkpoint written (--resume continues)",
     true},
    {kExitInternalError, "internal error: a broken invariant aborted the program (SIGABRT)", false},
};

/// The "Exit status" paragraph of a --help footer; `interruptible` adds the signal lines.
inline std::string exitStatusHelp(bool interruptible) {
  std::string s = "\nExit status:\n";
  for (const auto& row : kExitStatusTable) {
    if (row.interruptible_only && !interruptible) continue;
    char line[256];
    std::snprintf(line, sizeof line, "  %-4d %s\n", row.code, row.meaning);
    s += line;
  }
  return s;
}

}  // namespace subgrade::apps
