#pragma once
// The error of every file output of render/ (PNG, PNG sequences, movies).
#include <stdexcept>
#include <string>

namespace adl::render {

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The full path of an executable found on PATH (or name itself when it contains a
// '/' and is executable); empty when there is none.
std::string find_executable(const std::string& name);

}  // namespace adl::render
