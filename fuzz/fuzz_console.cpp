// libFuzzer target for console and scene input (issue 6): every input is (1) split into
// lines, each tried as a NAME=VALUE assignment and as a time, and (2) run as a Lua chunk in
// a sandboxed session (no files, bounded instructions and simulated time) driving a small
// fd run. Errors must come back as messages: a crash, hang or sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "app/cli.hpp"
#include "app/session/lua_session.hpp"
#include "app/session/run.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  adl::Params params;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    try {
      params.assign(line);
    } catch (const std::exception&) {
    }
    try {
      adl::app::parse_time(line, params.tilde_units());
    } catch (const std::exception&) {
    }
  }
  adl::Params small;
  small.set("fd_points", 40.0);
  adl::app::Run run(small, "fuzz");
  adl::app::LuaSession lua(run, "");
  lua.sandbox(200000, 0.2);
  std::string error;
  lua.run_string(text, "=fuzz", &error, false);
  return 0;
}
