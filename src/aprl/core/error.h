// Error types that the command line maps to exit codes: user input errors exit with 2.
// Messages name what is wrong and how to fix it (config key and allowed range, file and reason).
#pragma once

#include <stdexcept>
#include <string>

namespace aprl {

// Bad user input: a config key, a value, a command-line option, or a file a user pointed us at.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace aprl
