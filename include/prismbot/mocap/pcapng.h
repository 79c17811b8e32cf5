// The UDP datagrams of a pcapng capture (Ethernet, Linux cooked or raw IPv4
// links), for natnet_dump and the replaying test server. Throws ParseError
// naming the block that is malformed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "prismbot/mocap/byte_reader.h"

namespace prismbot {
namespace mocap {

struct UdpDatagram {
  double time = 0;                       // s, the capture's timestamp
  std::uint32_t src_ip = 0, dst_ip = 0;  // host order
  std::uint16_t src_port = 0, dst_port = 0;
  std::vector<std::uint8_t> payload;
};

std::vector<UdpDatagram> readPcapngUdp(const std::string& file);
std::string ipString(std::uint32_t ip);

}  // namespace mocap
}  // namespace prismbot
