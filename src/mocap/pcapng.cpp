#include "prismbot/mocap/pcapng.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>

namespace prismbot {
namespace mocap {
namespace {

struct Interface {
  std::uint16_t link_type = 0;
  double tick_s = 1e-6;  // if_tsresol default: microseconds
};

// IPv4 + UDP from the start of an IP header; false when it is not UDP over IPv4.
bool udpFromIp(const std::uint8_t* p, std::size_t n, UdpDatagram& d) {
  ByteReader r(p, n, true);
  if (n < 20 || (p[0] >> 4) != 4) return false;
  const std::size_t ihl = 4u * (p[0] & 0x0F);
  if (ihl < 20 || ihl + 8 > n || p[9] != 17) return false;
  r.skip(2, "IPv4 header");
  const std::uint16_t total = r.get<std::uint16_t>("IPv4 length");
  r.skip(8, "IPv4 header");
  d.src_ip = r.get<std::uint32_t>("IPv4 source");
  d.dst_ip = r.get<std::uint32_t>("IPv4 destination");
  r.skip(ihl - 20, "IPv4 options");
  d.src_port = r.get<std::uint16_t>("UDP source port");
  d.dst_port = r.get<std::uint16_t>("UDP destination port");
  const std::uint16_t udp_len = r.get<std::uint16_t>("UDP length");
  r.skip(2, "UDP checksum");
  if (udp_len < 8 || ihl + udp_len > n || ihl + udp_len > total) {
    throw ParseError("UDP length " + std::to_string(udp_len) + " runs past the captured packet");
  }
  d.payload.assign(p + ihl + 8, p + ihl + udp_len);
  return true;
}

}  // namespace

std::string ipString(std::uint32_t ip) {
  char b[20];
  std::snprintf(b, sizeof b, "%u.%u.%u.%u", ip >> 24, (ip >> 16) & 0xFF, (ip >> 8) & 0xFF,
                ip & 0xFF);
  return b;
}

std::vector<UdpDatagram> readPcapngUdp(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ParseError("cannot open capture " + file);
  const std::vector<std::uint8_t> data((std::istreambuf_iterator<char>(in)),
                                       std::istreambuf_iterator<char>());
  std::vector<UdpDatagram> out;
  std::vector<Interface> interfaces;
  std::size_t pos = 0;
  while (pos + 12 <= data.size()) {
    ByteReader head(data.data() + pos, data.size() - pos);
    const std::uint32_t type = head.get<std::uint32_t>("block type");
    const std::uint32_t length = head.get<std::uint32_t>("block length");
    if (length < 12 || length % 4 != 0 || pos + length > data.size()) {
      throw ParseError(file + ": block at byte " + std::to_string(pos) + " has bad length " +
                       std::to_string(length));
    }
    ByteReader body(data.data() + pos + 8, length - 12);
    if (type == 0x0A0D0D0A) {  // section header
      if (body.get<std::uint32_t>("byte-order magic") != 0x1A2B3C4D) {
        throw ParseError(file + ": big-endian pcapng sections are not supported");
      }
      interfaces.clear();
    } else if (type == 1) {  // interface description
      Interface itf;
      itf.link_type = body.get<std::uint16_t>("link type");
      body.skip(6, "reserved and snaplen");
      while (body.remaining() >= 4) {  // options: if_tsresol (9)
        const std::uint16_t code = body.get<std::uint16_t>("option code");
        const std::uint16_t len = body.get<std::uint16_t>("option length");
        if (code == 0) break;
        if (code == 9 && len >= 1) {
          const std::uint8_t res = body.get<std::uint8_t>("if_tsresol");
          itf.tick_s = (res & 0x80) ? std::pow(2.0, -(res & 0x7F)) : std::pow(10.0, -res);
          body.skip(((len + 3u) & ~3u) - 1, "option padding");
        } else {
          body.skip((len + 3u) & ~3u, "option");
        }
      }
      interfaces.push_back(itf);
    } else if (type == 6) {  // enhanced packet
      const std::uint32_t itf = body.get<std::uint32_t>("interface id");
      const std::uint32_t hi = body.get<std::uint32_t>("timestamp high");
      const std::uint32_t lo = body.get<std::uint32_t>("timestamp low");
      const std::uint32_t captured = body.get<std::uint32_t>("captured length");
      body.skip(4, "original length");
      body.need(captured, "packet data");
      if (itf >= interfaces.size()) throw ParseError(file + ": packet on an undeclared interface");
      const std::uint8_t* p = data.data() + pos + 8 + body.offset();
      UdpDatagram d;
      d.time =
          static_cast<double>((static_cast<std::uint64_t>(hi) << 32) | lo) * interfaces[itf].tick_s;
      std::size_t ip = 0;
      bool ok = true;
      switch (interfaces[itf].link_type) {
        case 1:  // Ethernet, with an optional 802.1Q tag
          ip = 14;
          if (captured >= 18 && p[12] == 0x81 && p[13] == 0x00) ip = 18;
          ok = captured > ip && p[ip - 2] == 0x08 && p[ip - 1] == 0x00;
          break;
        case 113:  // Linux cooked
          ip = 16;
          ok = captured > ip && p[14] == 0x08 && p[15] == 0x00;
          break;
        case 101:  // raw IP
        case 228:
          ip = 0;
          break;
        default:
          ok = false;
      }
      if (ok && captured > ip && udpFromIp(p + ip, captured - ip, d)) out.push_back(std::move(d));
    }
    pos += length;
  }
  return out;
}

}  // namespace mocap
}  // namespace prismbot
