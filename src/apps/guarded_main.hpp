#pragma once
/// The apps' shared error policy, with the statuses of exit_codes.hpp: bad input (InputError: one
/// line per problem) exits with kExitBadInput, an unreadable or unwritable file (IoError) with
/// kExitIoFailure, any other failure (e.g. an unhealthy step) with kExitFailed, always with the
/// program's name in front of the message.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <optional>
#include <string>

#include "apps/exit_codes.hpp"
#include "core/error.hpp"
#include "core/version.hpp"

namespace subgrade::apps {

/// Parses the command line (with --version, printing "PROGRAM VERSION"). Nothing: go on.
/// Otherwise the status to exit with: kExitSuccess after --help or --version was printed,
/// kExitBadInput after a bad option, reported in one line as "PROGRAM: MESSAGE" followed by `hint`.
inline std::optional<int> parseCommandLine(CLI::App& app, int argc, char** argv,
                                           const char* program, const char* hint = "") {
  app.set_version_flag("--version", std::string(program) + " " + version(),
                       "print the version and exit");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::fprintf(stderr, "%s: %s%s\n", program, e.what(), hint);
    return kExitBadInput;
  }
  return std::nullopt;
}

/// Runs `body` (returning the exit status) and turns what it throws into a status and a message.
template <class Body>
int guardedMain(const char* program, Body&& body) {
  try {
    return body();
  } catch (const InputError& e) {
    for (const auto& p : e.problems()) std::fprintf(stderr, "%s: %s\n", program, p.c_str());
    return kExitBadInput;
  } catch (const IoError& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return kExitIoFailure;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return kExitFailed;
  }
}

}  // namespace subgrade::apps
