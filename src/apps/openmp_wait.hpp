#pragma once
/// How long a thread of subgrade's OpenMP loops waits actively at a barrier before it sleeps.
///
/// libgomp's default (OMP_WAIT_POLICY unset) spins for about 300,000 iterations, milliseconds,
/// before a waiting thread sleeps. When another program competes for the cores, the spinning
/// thread holds the core its preempted partner needs, and every barrier of the step waits for a
/// time slice: the 14k bench at two threads beside one busy loop ran at 0.28 of its quiet rate.
/// A short spin (GOMP_SPINCOUNT = 1000, tens of microseconds) keeps the quiet rate and about
/// doubles the loaded one (docs/performance.md, "Under load"). libgomp reads the variable once,
/// when it is loaded, before main(); so the program sets it and executes itself again. A policy
/// the user has chosen (OMP_WAIT_POLICY or GOMP_SPINCOUNT in the environment) is left alone, and
/// setting one also skips the re-execution (under a tool that wraps the process, e.g. valgrind).
/// Results do not depend on it: it changes how threads wait, not what they compute.
#include <unistd.h>

#include <cstdlib>
#include <string>

namespace subgrade::apps {

/// libgomp's spin count [iterations] that useShortOpenMpSpin() sets.
inline constexpr const char* kShortSpinCount = "1000";

/// Re-executes the program (same argv) with GOMP_SPINCOUNT = kShortSpinCount unless the
/// environment already chooses a wait policy; call first in main(). Returns when nothing is to be
/// done or the re-execution failed (the program then runs with libgomp's default).
inline void useShortOpenMpSpin(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr || std::getenv("GOMP_SPINCOUNT") != nullptr) return;
  if (setenv("GOMP_SPINCOUNT", kShortSpinCount, 1) != 0) return;
  execv("/proc/self/exe", argv);
}

/// The wait policy in effect, for the logs: "GOMP_SPINCOUNT=1000", "OMP_WAIT_POLICY=passive", ...
/// or "libgomp's default" (neither set: the re-execution failed or was not asked for).
inline std::string openMpWaitPolicy() {
  std::string s;
  for (const char* name : {"OMP_WAIT_POLICY", "GOMP_SPINCOUNT"})
    if (const char* v = std::getenv(name))
      s += (s.empty() ? "" : " ") + std::string(name) + "=" + v;
  return s.empty() ? "libgomp's default" : s;
}

}  // namespace subgrade::apps
