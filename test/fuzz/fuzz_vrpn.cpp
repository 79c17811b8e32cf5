// libFuzzer target: any byte stream into the VRPN session after a valid
// cookie (or instead of one). Only ParseError may come out.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "prismbot/mocap/vrpn_client.h"

using namespace prismbot::mocap;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  VrpnSession session(data[0] & 1);
  std::vector<std::uint8_t> stream;
  if (data[0] & 2) stream = vrpn::cookie();
  stream.insert(stream.end(), data + 1, data + size);
  // Fed in pieces, as TCP delivers it.
  const std::size_t piece = 1 + (data[0] >> 2);
  try {
    for (std::size_t pos = 0; pos < stream.size(); pos += piece) {
      session.feed(stream.data() + pos, std::min(piece, stream.size() - pos), 1.0,
                   [](const BodyPose&) {});
    }
  } catch (const ParseError&) {
  }
  try {
    vrpn::parsePosQuat(std::vector<std::uint8_t>(data, data + size));
  } catch (const ParseError&) {
  }
  return 0;
}
