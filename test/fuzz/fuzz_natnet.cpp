// libFuzzer target: any datagram into the NatNet session, as the client would
// receive it, parsed as any supported version. Only ParseError may come out.
#include <cstddef>
#include <cstdint>

#include "prismbot/mocap/natnet_client.h"

using namespace prismbot::mocap;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const char* versions[] = {"",    "2.5", "2.6", "2.7", "2.9",
                                   "3.0", "3.1", "4.0", "4.1", "4.2"};
  if (size < 1) return 0;
  NatNetSession session(versions[data[0] % 10], {});
  // The rest may hold several datagrams: a SERVERINFO, then a frame, ...
  std::size_t pos = 1;
  while (pos < size) {
    const std::size_t n = std::min<std::size_t>(
        size - pos, 4 + (pos + 1 < size ? data[pos] | (data[pos + 1] << 8) : 0));
    session.handle(data + pos, n, 1.0, [](const BodyPose&) {});
    pos += n == 0 ? 1 : n;
  }
  natnet::FrameOfData f;
  try {
    f = natnet::parseFrame(data + 1, size - 1, natnet::parseVersion(versions[1 + data[0] % 9]));
  } catch (const ParseError&) {
  }
  try {
    natnet::parseModelDefinitions(data + 1, size - 1,
                                  natnet::parseVersion(versions[1 + data[0] % 9]));
  } catch (const ParseError&) {
  }
  return 0;
}
