#include "prismbot/mocap/net.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <stdexcept>

namespace prismbot {
namespace mocap {
namespace net {
namespace {

[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error(what + ": " + std::strerror(errno));
}

}  // namespace

sockaddr_in address(const std::string& ip, std::uint16_t port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  if (ip.empty()) {
    a.sin_addr.s_addr = htonl(INADDR_ANY);
  } else if (inet_pton(AF_INET, ip.c_str(), &a.sin_addr) != 1) {
    throw std::runtime_error("'" + ip + "' is not an IPv4 address");
  }
  return a;
}

std::string toString(const sockaddr_in& a) {
  char b[INET_ADDRSTRLEN];
  inet_ntop(AF_INET, &a.sin_addr, b, sizeof b);
  return std::string(b) + ":" + std::to_string(ntohs(a.sin_port));
}

Socket::~Socket() { close(); }

Socket& Socket::operator=(Socket&& o) noexcept {
  if (this != &o) {
    close();
    fd_ = o.fd_;
    o.fd_ = -1;
  }
  return *this;
}

void Socket::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

Socket udpSocket(const std::string& ip, std::uint16_t port, bool reuse) {
  Socket s(::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0));
  if (!s.valid()) fail("socket(UDP)");
  const int one = 1;
  if (reuse) {
    setsockopt(s.fd(), SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    setsockopt(s.fd(), SOL_SOCKET, SO_REUSEPORT, &one, sizeof one);
  }
  setsockopt(s.fd(), SOL_SOCKET, SO_TIMESTAMPNS, &one, sizeof one);
  const int buffer = 4 << 20;  // room for bursts of frames
  setsockopt(s.fd(), SOL_SOCKET, SO_RCVBUF, &buffer, sizeof buffer);
  const sockaddr_in a = address(ip, port);
  if (::bind(s.fd(), reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    fail("bind UDP " + toString(a));
  }
  return s;
}

void joinMulticast(const Socket& s, const std::string& group, const std::string& interface_ip) {
  ip_mreq m{};
  m.imr_multiaddr = address(group, 0).sin_addr;
  m.imr_interface = address(interface_ip, 0).sin_addr;
  if (setsockopt(s.fd(), IPPROTO_IP, IP_ADD_MEMBERSHIP, &m, sizeof m) != 0) {
    fail("joining multicast group " + group + " on interface " +
         (interface_ip.empty() ? std::string("(any)") : interface_ip));
  }
}

void setMulticastInterface(const Socket& s, const std::string& interface_ip) {
  const in_addr a = address(interface_ip, 0).sin_addr;
  if (setsockopt(s.fd(), IPPROTO_IP, IP_MULTICAST_IF, &a, sizeof a) != 0) {
    fail("IP_MULTICAST_IF " + interface_ip);
  }
  const unsigned char loop = 1;
  setsockopt(s.fd(), IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof loop);
}

void enableBroadcast(const Socket& s) {
  const int one = 1;
  if (setsockopt(s.fd(), SOL_SOCKET, SO_BROADCAST, &one, sizeof one) != 0) fail("SO_BROADCAST");
}

void sendTo(const Socket& s, const std::vector<std::uint8_t>& data, const sockaddr_in& to) {
  if (::sendto(s.fd(), data.data(), data.size(), 0, reinterpret_cast<const sockaddr*>(&to),
               sizeof to) < 0) {
    fail("sendto " + toString(to));
  }
}

std::string localAddressTowards(const std::string& ip, std::uint16_t port) {
  Socket s = udpSocket("", 0, false);
  const sockaddr_in to = address(ip, port);
  // connect() on a UDP socket only picks the route and the source address.
  if (::connect(s.fd(), reinterpret_cast<const sockaddr*>(&to), sizeof to) != 0) {
    throw std::runtime_error("no route to " + ip + ": " + std::strerror(errno) +
                             " (set local_address)");
  }
  sockaddr_in me{};
  socklen_t len = sizeof me;
  ::getsockname(s.fd(), reinterpret_cast<sockaddr*>(&me), &len);
  const std::string text = toString(me);
  return text.substr(0, text.rfind(':'));
}

std::uint16_t localPort(const Socket& s) {
  sockaddr_in a{};
  socklen_t n = sizeof a;
  getsockname(s.fd(), reinterpret_cast<sockaddr*>(&a), &n);
  return ntohs(a.sin_port);
}

double wallNow() {
  timespec t;
  clock_gettime(CLOCK_REALTIME, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

int receive(const std::vector<const Socket*>& sockets, int timeout_ms, Datagram& out) {
  std::vector<pollfd> fds;
  for (const Socket* s : sockets) fds.push_back({s->fd(), POLLIN, 0});
  const int r = ::poll(fds.data(), fds.size(), timeout_ms);
  if (r < 0) {
    if (errno == EINTR) return -1;
    fail("poll");
  }
  for (std::size_t i = 0; i < fds.size(); ++i) {
    if (!(fds[i].revents & POLLIN)) continue;
    // One receive buffer per thread: growing out.data to 64 KiB for every
    // datagram would zero it each time, on the path from arrival to pose.
    thread_local std::vector<std::uint8_t> buffer(65536);
    iovec io{buffer.data(), buffer.size()};
    char control[256];
    msghdr msg{};
    msg.msg_name = &out.from;
    msg.msg_namelen = sizeof out.from;
    msg.msg_iov = &io;
    msg.msg_iovlen = 1;
    msg.msg_control = control;
    msg.msg_controllen = sizeof control;
    const ssize_t n = ::recvmsg(fds[i].fd, &msg, MSG_DONTWAIT);
    if (n < 0) {
      if (errno == EAGAIN || errno == EINTR) continue;
      fail("recvmsg");
    }
    out.data.assign(buffer.begin(), buffer.begin() + n);
    out.arrival_s = 0;
    for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c; c = CMSG_NXTHDR(&msg, c)) {
      if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMPNS) {
        timespec t;
        std::memcpy(&t, CMSG_DATA(c), sizeof t);
        out.arrival_s = static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
      }
    }
    if (out.arrival_s == 0) out.arrival_s = wallNow();
    return static_cast<int>(i);
  }
  return -1;
}

Socket tcpConnect(const std::string& ip, std::uint16_t port, int timeout_ms) {
  Socket s(::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0));
  if (!s.valid()) fail("socket(TCP)");
  const sockaddr_in a = address(ip, port);
  if (::connect(s.fd(), reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0 &&
      errno != EINPROGRESS) {
    fail("connect " + toString(a));
  }
  pollfd p{s.fd(), POLLOUT, 0};
  if (::poll(&p, 1, timeout_ms) <= 0) {
    errno = ETIMEDOUT;
    fail("connect " + toString(a));
  }
  int err = 0;
  socklen_t len = sizeof err;
  getsockopt(s.fd(), SOL_SOCKET, SO_ERROR, &err, &len);
  if (err != 0) {
    errno = err;
    fail("connect " + toString(a));
  }
  const int one = 1;
  setsockopt(s.fd(), IPPROTO_TCP, 1 /* TCP_NODELAY */, &one, sizeof one);
  return s;
}

Socket tcpListen(const std::string& ip, std::uint16_t port) {
  Socket s(::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0));
  if (!s.valid()) fail("socket(TCP)");
  const int one = 1;
  setsockopt(s.fd(), SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  const sockaddr_in a = address(ip, port);
  if (::bind(s.fd(), reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    fail("bind TCP " + toString(a));
  }
  if (::listen(s.fd(), 4) != 0) fail("listen " + toString(a));
  return s;
}

Socket tcpAccept(const Socket& listener, int timeout_ms) {
  pollfd p{listener.fd(), POLLIN, 0};
  if (::poll(&p, 1, timeout_ms) <= 0) return Socket();
  Socket s(::accept4(listener.fd(), nullptr, nullptr, SOCK_CLOEXEC | SOCK_NONBLOCK));
  if (!s.valid()) fail("accept");
  const int one = 1;
  setsockopt(s.fd(), IPPROTO_TCP, 1 /* TCP_NODELAY */, &one, sizeof one);
  return s;
}

void sendAll(const Socket& s, const std::vector<std::uint8_t>& data) {
  std::size_t sent = 0;
  while (sent < data.size()) {
    const ssize_t n = ::send(s.fd(), data.data() + sent, data.size() - sent, MSG_NOSIGNAL);
    if (n < 0) {
      if (errno == EAGAIN || errno == EINTR) {
        pollfd p{s.fd(), POLLOUT, 0};
        ::poll(&p, 1, 100);
        continue;
      }
      fail("send");
    }
    sent += static_cast<std::size_t>(n);
  }
}

bool receiveSome(const Socket& s, std::vector<std::uint8_t>& buffer, int timeout_ms) {
  pollfd p{s.fd(), POLLIN, 0};
  if (::poll(&p, 1, timeout_ms) <= 0) return true;
  std::uint8_t b[65536];
  const ssize_t n = ::recv(s.fd(), b, sizeof b, MSG_DONTWAIT);
  if (n == 0) return false;
  if (n < 0) {
    if (errno == EAGAIN || errno == EINTR) return true;
    if (errno == ECONNRESET) return false;
    fail("recv");
  }
  buffer.insert(buffer.end(), b, b + n);
  return true;
}

}  // namespace net
}  // namespace mocap
}  // namespace prismbot
