#pragma once
// Runs stylevo-cli (STYLEVO_CLI_PATH, defined for tests/app/*) and captures its output and exit code.
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <sys/wait.h>

namespace stylevo::test {

struct CliRun {
  int exitCode = -1;
  std::string out; // stdout and stderr
};

inline CliRun runProgram(const std::string& program, const std::string& args) {
  CliRun r;
  const std::string cmd = "\"" + program + "\" " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

#ifdef STYLEVO_CLI_PATH
inline CliRun runCli(const std::string& args) {
  return runProgram(STYLEVO_CLI_PATH, args);
}
#endif

// True when `program` is an executable name found on PATH (e.g. xvfb-run, which the GUI tests need).
inline bool onPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  const std::string p = path ? path : "/usr/bin:/bin";
  size_t start = 0;
  while (start <= p.size()) {
    size_t end = p.find(':', start);
    if (end == std::string::npos) end = p.size();
    if (std::filesystem::exists(std::filesystem::path(p.substr(start, end - start)) / program)) return true;
    start = end + 1;
  }
  return false;
}

// The first line of text that starts with prefix, or "".
inline std::string lineStarting(const std::string& text, const std::string& prefix) {
  size_t at = 0;
  while (at < text.size()) {
    const size_t nl = text.find('\n', at);
    const std::string line = text.substr(at, nl == std::string::npos ? std::string::npos : nl - at);
    if (line.rfind(prefix, 0) == 0) return line;
    if (nl == std::string::npos) break;
    at = nl + 1;
  }
  return "";
}

// The last non-empty line of text.
inline std::string lastLine(const std::string& text) {
  size_t end = text.find_last_not_of('\n');
  if (end == std::string::npos) return "";
  const size_t start = text.rfind('\n', end);
  return text.substr(start == std::string::npos ? 0 : start + 1,
                     end - (start == std::string::npos ? 0 : start + 1) + 1);
}

} // namespace stylevo::test
