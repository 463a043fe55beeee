// LD_PRELOAD shim for the libtraci backend's `sumo --remote-port` server. SUMO 1.15's TraCI
// server (tcpip::Socket::accept) binds INADDR_ANY and has no option for the address, so the
// simulation would be reachable from every interface; this bind() turns an IPv4 INADDR_ANY
// bind into 127.0.0.1 (every other bind is passed through unchanged). Built as its own
// module (not part of sd_sumo_bridge: it must never replace bind() in our own process).
#include <dlfcn.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <cstring>

extern "C" int bind(int fd, const sockaddr* addr, socklen_t len) {
  using BindFn = int (*)(int, const sockaddr*, socklen_t);
  static BindFn real_bind = reinterpret_cast<BindFn>(dlsym(RTLD_NEXT, "bind"));
  if (addr != nullptr && addr->sa_family == AF_INET && len >= sizeof(sockaddr_in)) {
    sockaddr_in local;
    std::memcpy(&local, addr, sizeof local);
    if (local.sin_addr.s_addr == htonl(INADDR_ANY)) {
      local.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
      return real_bind(fd, reinterpret_cast<const sockaddr*>(&local), sizeof local);
    }
  }
  return real_bind(fd, addr, len);
}
