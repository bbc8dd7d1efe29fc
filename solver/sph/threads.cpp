#include "solver/sph/threads.hpp"

#include <atomic>

namespace adl::sph {
namespace {
std::atomic<int> g_threads{1};
}

int particle_threads() { return g_threads.load(std::memory_order_relaxed); }
void set_particle_threads(int n) { g_threads.store(n < 1 ? 1 : n, std::memory_order_relaxed); }
bool have_openmp() {
#ifdef ADL_HAVE_OPENMP
  return true;
#else
  return false;
#endif
}

}  // namespace adl::sph
