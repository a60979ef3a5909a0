#pragma once
// The one exception type the core throws for bad input, bad parameters and numerical failure.
// The scripting layer turns it into a Lua error `ps.<function>: <message>`; the app prints it and exits 1.
#include <stdexcept>
#include <string>

namespace ps {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// Throws ps::Error with the message when the condition fails: for checks on user input and parameters.
inline void require(bool condition, const std::string& message) {
  if (!condition) throw Error(message);
}

}  // namespace ps
