// Errors that cross module boundaries. apps/main.cpp maps them to exit codes:
// InputError -> 1 (bad scene, option or file; nothing was overwritten),
// RuntimeFailure -> 2 (the run itself failed, e.g. numerical blow-up),
// Stopped -> 128 + the signal (a run asked to stop by SIGINT or SIGTERM did).
#pragma once
#include <stdexcept>
#include <string>

namespace chainscope::sim {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class RuntimeFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Stopped : public std::runtime_error {
 public:
  Stopped(int signal, const std::string& what) : std::runtime_error(what), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

}  // namespace chainscope::sim
