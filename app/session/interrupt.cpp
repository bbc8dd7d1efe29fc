#include "app/session/interrupt.hpp"

#include <atomic>

namespace adl::app {
namespace {
std::atomic<bool> g_requested{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");
}  // namespace

void request_interrupt() { g_requested.store(true, std::memory_order_relaxed); }
bool interrupt_requested() { return g_requested.load(std::memory_order_relaxed); }
void clear_interrupt() { g_requested.store(false, std::memory_order_relaxed); }

}  // namespace adl::app
