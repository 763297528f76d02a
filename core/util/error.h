#pragma once
// Errors raised by stylevo_core on bad input. The message names the file or object and the fault.
#include <stdexcept>
#include <string>

namespace stylevo {

class Error : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// Thrown for malformed or mismatched input files; `what()` is "<file>: <fault>".
class InputError : public Error {
public:
  InputError(const std::string& source, const std::string& fault) : Error(source + ": " + fault), source_(source) {}
  const std::string& source() const { return source_; }

private:
  std::string source_;
};

} // namespace stylevo
