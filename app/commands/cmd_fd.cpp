// adlayer fd: quasi-static finite-difference solution (paper Fig. 2; Shu 1983).
#include "app/commands/commands.hpp"
#include "app/commands/profile_command.hpp"

namespace {
int run_fd(const std::vector<std::string>& args, const std::string& command_line) {
  return adl::app::run_profile_command({"fd", {"B_c", "rho_c", "flux", "z_half"}, nullptr}, args,
                                       command_line);
}
}  // namespace

ADL_COMMAND("fd",
            "[--set NAME=VALUE]... --times T1,T2,... --out DIR [--frames DIR] [--png FILE] "
            "[--movie FILE.mp4] [--fps N] [--layout NAME] [--size WxH] [--units tilde|physical]",
            "quasi-static finite-difference solution of eqs. (16)-(19) (paper Fig. 2)", run_fd);
