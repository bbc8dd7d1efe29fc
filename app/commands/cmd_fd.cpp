// adlayer fd: quasi-static finite-difference solution (paper Fig. 2; Shu 1983).
#include "app/commands/commands.hpp"
#include "app/commands/profile_command.hpp"

namespace {
adl::app::Runner define_fd(CLI::App& app) {
  return adl::app::define_profile_command(app, {"fd", {"B_c", "rho_c", "flux", "z_half"}, nullptr});
}
}  // namespace

ADL_COMMAND("fd", "--times T1,T2,... --out DIR [--set NAME=VALUE]... [picture options]",
            "quasi-static finite-difference solution of eqs. (16)-(19) (paper Fig. 2)",
            "  adlayer fd --times 0,3,5,10,20 --out out/fig2          # the paper's Fig. 2 data\n"
            "  adlayer fd --times 5.65e4yr --set alpha0=4 --out out/a4 --png out/a4/last.png\n",
            define_fd);
