#pragma once
// GLPK allocates its environment lazily per thread and never frees it: a thread that solves LPs
// calls this first, and the environment is freed when the thread exits (planner and shake workers
// are threads of their own; without it every worker leaks GLPK's environment).
#include <glpk.h>

namespace graspgen {

inline void freeGlpkAtThreadExit() {
  struct Env {
    ~Env() { glp_free_env(); }
  };
  thread_local Env env;  // constructed on this thread's first call
  (void)env;
}

}  // namespace graspgen
