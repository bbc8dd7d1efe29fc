#include "app/sweep/sweep_run.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <stdexcept>

namespace adl::app::sweep {
namespace {
using Clock = std::chrono::steady_clock;

// The child: stdout and stderr to CASE/log.txt, then the case's command line.
[[noreturn]] void exec_case(const Case& c, const std::string& log) {
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    ::dup2(fd, STDOUT_FILENO);
    ::dup2(fd, STDERR_FILENO);
    ::close(fd);
  }
  std::vector<char*> argv;
  for (const auto& w : c.argv) argv.push_back(const_cast<char*>(w.c_str()));
  argv.push_back(nullptr);
  ::execv(argv[0], argv.data());
  std::fprintf(stderr, "adlayer sweep: cannot run %s: %s\n", argv[0], std::strerror(errno));
  ::_exit(127);
}

pid_t start_case(const Plan& plan, const Case& c) {
  const std::string dir = plan.out_dir + "/" + c.folder;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("sweep: cannot create '" + dir + "': " + ec.message());
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("sweep: fork failed: ") + std::strerror(errno));
  if (pid == 0) exec_case(c, dir + "/log.txt");
  return pid;
}

int exit_status(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

std::string values_text(const Case& c) {
  std::string s;
  for (const auto& [n, v] : c.values) s += (s.empty() ? "" : " ") + n + "=" + v;
  return s;
}
}  // namespace

std::vector<Outcome> run_local(const Plan& plan, int jobs) {
  std::vector<Outcome> out(plan.cases.size());
  std::map<pid_t, std::pair<size_t, Clock::time_point>> running;
  size_t next = 0, done = 0;
  const Clock::time_point sweep_start = Clock::now();
  while (done < plan.cases.size()) {
    while (next < plan.cases.size() && int(running.size()) < jobs) {
      running[start_case(plan, plan.cases[next])] = {next, Clock::now()};
      ++next;
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("sweep: waitpid failed: ") + std::strerror(errno));
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;  // not one of ours
    const auto [index, start] = it->second;
    running.erase(it);
    out[index] = {exit_status(status), std::chrono::duration<double>(Clock::now() - start).count(),
                  std::chrono::duration<double>(start - sweep_start).count()};
    ++done;
    const Case& c = plan.cases[index];
    std::printf("sweep: [%zu/%zu] case %zu (%s): %s in %.2f s%s\n", done, plan.cases.size(), index,
                values_text(c).c_str(), out[index].exit_status == 0 ? "done" : "FAILED",
                out[index].wall_s,
                out[index].exit_status == 0
                    ? ""
                    : (", exit status " + std::to_string(out[index].exit_status) + ", see " +
                       plan.out_dir + "/" + c.folder + "/log.txt").c_str());
    std::fflush(stdout);
  }
  return out;
}

}  // namespace adl::app::sweep
