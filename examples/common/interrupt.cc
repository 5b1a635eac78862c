#include "examples/common/interrupt.h"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstring>

namespace blocksim {

namespace {

// Built before any signal can come; the handler only reads them (write and _exit are
// async-signal-safe, and so is a lock-free atomic's load).
char head[512], tail[1024];
std::atomic<std::int64_t> stored{0};
static_assert(std::atomic<std::int64_t>::is_always_lock_free);

void Copy(char* to, std::size_t size, const std::string& text) {
  std::strncpy(to, text.c_str(), size - 1);
  to[size - 1] = '\0';
}

void OnInterrupt(int) {
  char digits[24];
  int n = 0;
  std::int64_t v = stored.load();
  do {
    digits[sizeof digits - 1 - n++] = static_cast<char>('0' + v % 10);
    v /= 10;
  } while (v > 0 && n < static_cast<int>(sizeof digits));
  ssize_t ignored = ::write(STDERR_FILENO, head, std::strlen(head));
  ignored = ::write(STDERR_FILENO, digits + sizeof digits - n, static_cast<std::size_t>(n));
  ignored = ::write(STDERR_FILENO, tail, std::strlen(tail));
  (void)ignored;
  ::_exit(130);
}

}  // namespace

void ExitOnInterrupt(const std::string& program, const std::string& unit,
                     const std::string& where) {
  Copy(head, sizeof head, "\n" + program + ": interrupted after storing ");
  Copy(tail, sizeof tail,
       " " + unit + " in " + where + " in this run; the same command resumes from there\n");
  struct sigaction action {};
  action.sa_handler = OnInterrupt;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

void CountStored() { stored.fetch_add(1); }

}  // namespace blocksim
