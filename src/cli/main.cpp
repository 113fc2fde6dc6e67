// recur's entry point. The command runs on a thread with a large stack: models and
// properties are parsed and their formulas expanded recursively, and deeply nested input
// must reach the front end's located depth limits (an error with file:line:col) rather than
// overflow the stack first; sanitizer builds need several times the stack of a release build.
// The stack is virtual memory: only the pages a run touches become resident.
#include <pthread.h>

#include "cli/app.h"

namespace {

struct Call {
  int argc;
  char** argv;
  int exit_code;
};

void* run_command(void* p) {
  Call* call = static_cast<Call*>(p);
  call->exit_code = recur::cli::run(call->argc, call->argv);
  return nullptr;
}

}  // namespace

int main(int argc, char** argv) {
  Call call{argc, argv, 70};
  pthread_attr_t attr;
  pthread_t thread;
  if (pthread_attr_init(&attr) == 0 && pthread_attr_setstacksize(&attr, size_t{512} << 20) == 0 &&
      pthread_create(&thread, &attr, run_command, &call) == 0) {
    pthread_join(thread, nullptr);
    pthread_attr_destroy(&attr);
    return call.exit_code;
  }
  return recur::cli::run(argc, argv);  // no thread: the process's own stack
}
