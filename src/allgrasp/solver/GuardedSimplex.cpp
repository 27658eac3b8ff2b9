#include "allgrasp/solver/GuardedSimplex.hpp"

#include <ClpSimplex.hpp>
#include <csetjmp>
#include <csignal>

#include <atomic>
#include <mutex>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define ALLGRASP_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define ALLGRASP_SANITIZED 1
#endif
#endif

namespace allgrasp {
namespace {

// The innermost guarded call of this thread, or null outside one.
thread_local sigjmp_buf* active_call = nullptr;
struct sigaction previous_handler;
std::atomic<long> contained{0};

void on_abort(int signal, siginfo_t* info, void* context) {
  if (sigjmp_buf* call = active_call) {
    active_call = nullptr;
    contained.fetch_add(1, std::memory_order_relaxed);
    siglongjmp(*call, 1);
  }
  // Not an abort of CLP inside a guarded call: what would have happened without this handler.
  if (previous_handler.sa_flags & SA_SIGINFO) {
    previous_handler.sa_sigaction(signal, info, context);
  } else if (previous_handler.sa_handler != SIG_DFL && previous_handler.sa_handler != SIG_IGN) {
    previous_handler.sa_handler(signal);
  } else {
    sigaction(SIGABRT, &previous_handler, nullptr);
    raise(SIGABRT);
  }
}

void install_handler() {
  static std::once_flag once;
  std::call_once(once, [] {
    struct sigaction action {};
    action.sa_sigaction = on_abort;
    // SA_NODEFER: a second abort (outside any guarded call, after a contained one) must not
    // find SIGABRT blocked.
    action.sa_flags = SA_SIGINFO | SA_NODEFER;
    sigemptyset(&action.sa_mask);
    sigaction(SIGABRT, &action, &previous_handler);
  });
}

}  // namespace

bool simplex_aborts_are_contained() {
#ifdef ALLGRASP_SANITIZED
  return false;
#else
  return true;
#endif
}

bool guarded_dual(ClpSimplex& lp, int values_pass, int start_finish_options) {
  if (!simplex_aborts_are_contained()) {
    lp.dual(values_pass, start_finish_options);
    return true;
  }
  install_handler();
  sigjmp_buf call;
  sigjmp_buf* const outer = active_call;
  // The signal mask is saved and restored: glibc's abort() unblocks SIGABRT before raising it,
  // other C libraries may not.
  if (sigsetjmp(call, 1) != 0) {
    active_call = outer;
    return false;
  }
  active_call = &call;
  lp.dual(values_pass, start_finish_options);
  active_call = outer;
  return true;
}

long contained_simplex_aborts() { return contained.load(std::memory_order_relaxed); }

}  // namespace allgrasp
