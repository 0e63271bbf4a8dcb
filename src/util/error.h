#pragma once
// The one error type of pcmdm: what failed and where, thrown where an input is read,
// caught once in main and printed as one line (exit 2 for bad input, 1 for internal failures).
#include <stdexcept>
#include <string>

namespace pcmdm {

enum class ErrorKind { BadInput, Internal };

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  ErrorKind kind() const { return kind_; }

 private:
  ErrorKind kind_;
};

// "walk.bvh: line 12: expected 132 channel values, found 96"
[[noreturn]] void fail_input(const std::string& where, const std::string& what);
[[noreturn]] void fail_internal(const std::string& what);

// Throws BadInput with "<where>: <what>" unless cond holds.
inline void check_input(bool cond, const std::string& where, const std::string& what) {
  if (!cond) fail_input(where, what);
}

}  // namespace pcmdm
