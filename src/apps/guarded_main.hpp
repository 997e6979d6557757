#pragma once
/// The apps' shared error policy: bad input (InputError: one line per problem) and unreadable or
/// unwritable files (IoError) exit with status 2, any other failure (e.g. an unhealthy step)
/// with 3, always with the program's name in front of the message.
#include <cstdio>
#include <exception>

#include "core/error.hpp"

namespace subgrade::apps {

template <class Body>
int guardedMain(const char* program, Body&& body) {
  try {
    return body();
  } catch (const InputError& e) {
    for (const auto& p : e.problems()) std::fprintf(stderr, "%s: %s\n", program, p.c_str());
    return 2;
  } catch (const IoError& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return 3;
  }
}

}  // namespace subgrade::apps
