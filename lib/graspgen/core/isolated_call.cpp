// fork + pipe. The child writes one tagged message: 'R' + result bytes, 'E' + a serialised
// graspgen::Error, 'M' (std::bad_alloc) or 'X' + an exception's text. Anything else (no complete
// message, a signal, a non-zero exit) is a crash. The parent reads while polling against the wall
// budget, so a child that blocks or spins is killed, and a large result never fills the pipe.
#include "graspgen/core/isolated_call.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <new>

#include "graspgen/core/error.hpp"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define GRASPGEN_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define GRASPGEN_SANITIZED 1
#endif
#endif

// sanitizer runtimes (and libFuzzer through them) call a death callback before they exit on a
// report; the child must not run the parent's (libFuzzer would save the input as its own crash)
extern "C" void __sanitizer_set_death_callback(void (*callback)(void)) __attribute__((weak));

namespace graspgen {

bool sanitizerBuild() {
#ifdef GRASPGEN_SANITIZED
  return true;
#else
  return false;
#endif
}

namespace {

void putU64(std::string& s, std::uint64_t v) { s.append(reinterpret_cast<const char*>(&v), sizeof v); }
void putString(std::string& s, const std::string& t) {
  putU64(s, t.size());
  s += t;
}

bool getU64(const std::string& s, std::size_t& at, std::uint64_t& v) {
  if (s.size() - at < sizeof v) return false;
  std::memcpy(&v, s.data() + at, sizeof v);
  at += sizeof v;
  return true;
}
bool getString(const std::string& s, std::size_t& at, std::string& t) {
  std::uint64_t n = 0;
  if (!getU64(s, at, n) || s.size() - at < n) return false;
  t.assign(s, at, n);
  at += n;
  return true;
}

void writeAll(int fd, const std::string& s) {
  std::size_t done = 0;
  while (done < s.size()) {
    const ssize_t w = ::write(fd, s.data() + done, s.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return;  // the parent is gone or gave up: nothing left to do
    done += static_cast<std::size_t>(w);
  }
}

// address space mapped now (bytes), from /proc/self/statm; 0 when unknown
std::uint64_t mappedBytes() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  unsigned long long pages = 0;
  const int n = std::fscanf(f, "%llu", &pages);
  std::fclose(f);
  return n == 1 ? pages * static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE)) : 0;
}

[[noreturn]] void childMain(int fd, pid_t parent, const std::function<std::string()>& work, const IsolationLimits& limits) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(3);
  // only our pipe end stays open: another thread's child must not hold its pipe open (its parent
  // would wait for that child's end instead of its own), nor may work() touch the parent's files
  if (fd > 3) ::close_range(3, static_cast<unsigned>(fd - 1), 0);
  ::close_range(static_cast<unsigned>(fd + 1), ~0u, 0);
  // the parent's handlers remove its temporary files: not the child's job
  ::signal(SIGINT, SIG_DFL);
  ::signal(SIGTERM, SIG_DFL);
  ::signal(SIGPIPE, SIG_DFL);
  // a fault ends the child by its signal (no handler of the parent's, e.g. a fuzzer's, runs)
  for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) ::signal(sig, SIG_DFL);
  if (__sanitizer_set_death_callback) __sanitizer_set_death_callback(nullptr);
  const rlimit no_core{0, 0};
  ::setrlimit(RLIMIT_CORE, &no_core);
  const rlim_t cpu = static_cast<rlim_t>(std::ceil(std::max(1.0, limits.cpu_seconds)));
  const rlimit cpu_limit{cpu, cpu + 1};
  ::setrlimit(RLIMIT_CPU, &cpu_limit);
  if (limits.memory_bytes > 0 && !sanitizerBuild()) {
    const rlim_t as = static_cast<rlim_t>(mappedBytes() + limits.memory_bytes);
    const rlimit as_limit{as, as};
    ::setrlimit(RLIMIT_AS, &as_limit);
  }
  std::string message, result;  // the tag (and an error's fields), then work()'s bytes uncopied
  try {
    result = work();
    message = "R";
  } catch (const Error& e) {
    message = "E";
    putU64(message, e.kind() == ErrorKind::BadInput ? 0 : 1);
    putString(message, e.file());
    putString(message, e.where());
    putString(message, e.problem());
    putString(message, e.fix());
  } catch (const std::bad_alloc&) {
    message = "M";
  } catch (const std::exception& e) {
    message = std::string("X") + e.what();
  } catch (...) {
    message = "Xan exception of unknown type";
  }
  writeAll(fd, message);
  writeAll(fd, result);
  ::close(fd);
  ::_exit(0);
}

std::string describeStatus(int status) {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    const char* name = ::strsignal(sig);
    return "signal " + std::to_string(sig) + (name ? std::string(" (") + name + ")" : std::string());
  }
  return "exit status " + std::to_string(WEXITSTATUS(status));
}

// what the parent read from the child's pipe: the message's tag byte kept apart, so that the
// rest becomes result.bytes without a copy
struct ChildMessage {
  char tag = 0;
  bool tagged = false;
  std::string received;
  bool timed_out = false;
};

// reads the pipe fd until EOF or the wall deadline, polling so that a child that blocks or spins
// is caught
ChildMessage readChild(int fd, double wall_seconds) {
  ChildMessage m;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(wall_seconds);
  char buf[1 << 16];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0) {
      m.timed_out = true;
      break;
    }
    pollfd p{fd, POLLIN, 0};
    const int r = ::poll(&p, 1, static_cast<int>(std::min<long long>(left, 1 << 30)));
    if (r < 0 && errno == EINTR) continue;
    if (r == 0) continue;  // the deadline is checked at the top
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // EOF: the child wrote its message or died
    std::size_t skip = 0;
    if (!m.tagged) {
      m.tag = buf[0];
      m.tagged = true;
      skip = 1;
    }
    m.received.append(buf + skip, static_cast<std::size_t>(n) - skip);
  }
  return m;
}

// the outcome of a child that ended with status after sending m; an Error it sent is rethrown
IsolatedResult decodeChild(ChildMessage& m, int status) {
  IsolatedResult result;
  if (m.timed_out || (WIFSIGNALED(status) && (WTERMSIG(status) == SIGXCPU || WTERMSIG(status) == SIGKILL))) {
    result.outcome = IsolatedOutcome::TimedOut;
    result.detail = m.timed_out ? "wall-time budget" : "CPU-time budget";
    return result;
  }
  const bool clean_exit = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (!clean_exit || !m.tagged) {
    result.outcome = IsolatedOutcome::Crashed;
    result.detail = describeStatus(status);
    return result;
  }
  if (m.tag == 'R') {
    result.outcome = IsolatedOutcome::Ok;
    result.bytes = std::move(m.received);
    return result;
  }
  if (m.tag == 'M') {
    result.outcome = IsolatedOutcome::OutOfMemory;
    return result;
  }
  if (m.tag == 'X') {
    result.outcome = IsolatedOutcome::Failed;
    result.detail = std::move(m.received);
    return result;
  }
  std::size_t at = 0;
  std::uint64_t kind = 0;
  std::string file, where, problem, fix;
  const std::string& received = m.received;
  if (m.tag == 'E' && getU64(received, at, kind) && getString(received, at, file) && getString(received, at, where) &&
      getString(received, at, problem) && getString(received, at, fix) && at == received.size())
    throw Error(file, where, problem, fix, kind == 0 ? ErrorKind::BadInput : ErrorKind::Internal);
  result.outcome = IsolatedOutcome::Crashed;
  result.detail = "a damaged answer";
  return result;
}

}  // namespace

IsolatedResult runIsolated(const std::function<std::string()>& work, const IsolationLimits& limits) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0)
    throw Error("", "", std::string("could not create a pipe: ") + std::strerror(errno), "", ErrorKind::Internal);
  std::fflush(nullptr);  // nothing buffered here is written twice
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int err = errno;
    ::close(fds[0]);
    ::close(fds[1]);
    throw Error("", "", std::string("could not start a child process: ") + std::strerror(err), "", ErrorKind::Internal);
  }
  if (pid == 0) {
    ::close(fds[0]);
    childMain(fds[1], parent, work, limits);
  }
  ::close(fds[1]);
  ChildMessage m = readChild(fds[0], limits.wall_seconds);
  ::close(fds[0]);
  if (m.timed_out) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return decodeChild(m, status);
}

}  // namespace graspgen
