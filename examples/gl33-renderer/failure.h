// Failure: the one error of gl33-renderer. main prints its message as one line and exits 2.
#pragma once

#include <stdexcept>
#include <string>

namespace gl33 {

class Failure : public std::runtime_error {
 public:
  explicit Failure(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace gl33
