// UsageError: a bad command-line value; the message names the flag, the value and what is accepted.
#pragma once

#include <stdexcept>
#include <string>

#include "util/utf8.h"

namespace phonglab {

class UsageError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
    // "--flag "value": expected <accepted>", the value as valueForMessage writes it.
    UsageError(const std::string& flag, const std::string& value, const std::string& accepted)
        : std::runtime_error(flag + " \"" + valueForMessage(value) + "\": expected " + accepted) {}
};

// Process exit codes: 2 for a bad command line, 1 for a failure at run time.
inline constexpr int kExitUsage = 2;
inline constexpr int kExitRuntime = 1;

}  // namespace phonglab
