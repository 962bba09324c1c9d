// Small helpers for the tests that start real servers (PostgreSQL, Slurm, munge): a free local
// port, whether a pid is a live process, and stopping one by its pid.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/types.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <string>
#include <thread>

namespace pbrcheck::test {

// A port nothing listens on now: the kernel's choice for port 0 of 127.0.0.1.
inline int freePort() {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t n = sizeof a;
  int port = 0;
  if (::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
      ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &n) == 0)
    port = ntohs(a.sin_port);
  ::close(s);
  return port;
}

// Running, not a zombie that no one reaps (a container's pid 1 may not).
inline bool alive(pid_t pid) {
  if (pid <= 0 || ::kill(pid, 0) != 0) return false;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string pid_field, comm, state;
  stat >> pid_field >> comm >> state;
  return state != "Z";
}

// SIGTERM, up to `seconds` for it to go, then SIGKILL.
inline void stopByPid(pid_t pid, double seconds = 10.0) {
  if (!alive(pid)) return;
  ::kill(pid, SIGTERM);
  for (int i = 0; i < static_cast<int>(seconds * 20) && alive(pid); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  if (alive(pid)) ::kill(pid, SIGKILL);
  for (int i = 0; i < 100 && alive(pid); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
}

// The first number in a pid file, 0 where there is none.
inline pid_t pidInFile(const std::string& file) {
  std::ifstream in(file);
  pid_t pid = 0;
  in >> pid;
  return pid;
}

}  // namespace pbrcheck::test
