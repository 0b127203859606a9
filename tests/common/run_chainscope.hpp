// Runs the built `chainscope` binary (CHAINSCOPE_BINARY, set by tests/CMakeLists.txt) the
// way a user does, through the shell, and returns its exit code and what it printed.
#pragma once
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "common/slurp.hpp"

namespace chainscope::test {

struct CliResult {
  int exit_code = -1;  // -1 if the process did not exit normally
  std::string out, err;
  std::string both() const { return out + err; }  // stdout, then stderr
};

// A path as one shell word, in single quotes (appended piece by piece: GCC 12 warns falsely,
// -Wrestrict, on "'" + s + "'").
inline std::string quoted(const std::filesystem::path& path) {
  std::string s(1, '\'');
  s.append(path.string());
  s.push_back('\'');
  return s;
}

// `args` are shell words after the binary's name, quoted by the caller where needed. The
// output is captured in `scratch`/stdout.txt and stderr.txt (`scratch` must exist; the
// files are overwritten). With `cwd`, the command runs in that folder.
inline CliResult run_chainscope(const std::string& args, const std::filesystem::path& scratch,
                                const std::filesystem::path& cwd = {}) {
  const std::filesystem::path out = scratch / "stdout.txt", err = scratch / "stderr.txt";
  std::string cmd;
  if (!cwd.empty()) cmd.append("cd '").append(cwd.string()).append("' && ");
  cmd.append("'").append(CHAINSCOPE_BINARY).append("' ").append(args);
  cmd.append(" >'").append(out.string()).append("' 2>'").append(err.string()).append("'");
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

}  // namespace chainscope::test
