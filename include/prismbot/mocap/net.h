// Thin POSIX socket helpers for the mocap clients and test servers (IPv4).
// Errors throw std::runtime_error naming the call, the address and errno.
#pragma once

#include <netinet/in.h>

#include <cstdint>
#include <string>
#include <vector>

namespace prismbot {
namespace mocap {
namespace net {

sockaddr_in address(const std::string& ip, std::uint16_t port);  // "" = INADDR_ANY
std::string toString(const sockaddr_in& a);

class Socket {
 public:
  Socket() = default;
  explicit Socket(int fd) : fd_(fd) {}
  ~Socket();
  Socket(Socket&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
  Socket& operator=(Socket&& o) noexcept;
  Socket(const Socket&) = delete;
  Socket& operator=(const Socket&) = delete;
  int fd() const { return fd_; }
  bool valid() const { return fd_ >= 0; }
  void close();

 private:
  int fd_ = -1;
};

// UDP: bound to ip:port (port 0 = ephemeral), SO_REUSEADDR when asked,
// SO_TIMESTAMPNS on so every datagram carries its kernel arrival time.
Socket udpSocket(const std::string& ip, std::uint16_t port, bool reuse);
void joinMulticast(const Socket& s, const std::string& group, const std::string& interface_ip);
void setMulticastInterface(const Socket& s, const std::string& interface_ip);
void enableBroadcast(const Socket& s);
void sendTo(const Socket& s, const std::vector<std::uint8_t>& data, const sockaddr_in& to);
std::uint16_t localPort(const Socket& s);
// This machine's IPv4 address on the interface the kernel routes to ip:port
// by (no packet is sent). Throws std::runtime_error naming ip when no route exists.
std::string localAddressTowards(const std::string& ip, std::uint16_t port);

struct Datagram {
  std::vector<std::uint8_t> data;
  sockaddr_in from{};
  double arrival_s = 0;  // CLOCK_REALTIME from the kernel's timestamp
};
// Waits up to timeout_ms for a datagram on any socket; returns the index of
// the socket that had one (-1 on timeout). Datagrams up to 64 KiB.
int receive(const std::vector<const Socket*>& sockets, int timeout_ms, Datagram& out);

// TCP.
Socket tcpConnect(const std::string& ip, std::uint16_t port, int timeout_ms);
Socket tcpListen(const std::string& ip, std::uint16_t port);
// Waits up to timeout_ms; an invalid Socket on timeout.
Socket tcpAccept(const Socket& listener, int timeout_ms);
void sendAll(const Socket& s, const std::vector<std::uint8_t>& data);
// Appends what is available (waiting up to timeout_ms); false when the peer closed.
bool receiveSome(const Socket& s, std::vector<std::uint8_t>& buffer, int timeout_ms);

double wallNow();  // CLOCK_REALTIME, s

}  // namespace net
}  // namespace mocap
}  // namespace prismbot
