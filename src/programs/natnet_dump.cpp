// natnet_dump: decodes NatNet packets from .bin files (one UDP payload each)
// or a pcapng capture, and prints them.
//   natnet_dump [--version 3.0] [--frames-only] FILE...
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <string>

#include "prismbot/common/command_line.h"
#include "prismbot/mocap/natnet.h"
#include "prismbot/mocap/pcapng.h"

using namespace prismbot::mocap;
using namespace prismbot::mocap::natnet;

namespace {

struct State {
  Version version;
  std::uint64_t clock_hz = 0;
  std::map<int, std::string> names;
  bool frames_only = false;
  unsigned long malformed = 0;
};

const char* messageName(int id) {
  switch (id) {
    case kConnect:
      return "CONNECT";
    case kServerInfo:
      return "SERVERINFO";
    case kRequest:
      return "REQUEST";
    case kResponse:
      return "RESPONSE";
    case kRequestModelDef:
      return "REQUEST_MODELDEF";
    case kModelDef:
      return "MODELDEF";
    case kRequestFrameOfData:
      return "REQUEST_FRAMEOFDATA";
    case kFrameOfData:
      return "FRAMEOFDATA";
    case kMessageString:
      return "MESSAGESTRING";
    case kDisconnect:
      return "DISCONNECT";
    case kKeepAlive:
      return "KEEPALIVE";
    case kEchoRequest:
      return "ECHOREQUEST";
    case kEchoResponse:
      return "ECHORESPONSE";
    case kDiscovery:
      return "DISCOVERY";
    default:
      return "UNKNOWN";
  }
}

void dump(const std::uint8_t* p, std::size_t n, const std::string& where, State& s) {
  try {
    const Header h = parseHeader(p, n);
    const std::uint8_t* payload = p + 4;
    // --frames-only hides the other packets; they are still read (the
    // version, the clock and the names come from them).
    const bool quiet = s.frames_only && h.id != kFrameOfData;
    const auto say = [quiet](const char* format, auto... args) {
      if (!quiet) std::printf(format, args...);
    };
    say("%s %s (%d), %u payload bytes\n", where.c_str(), messageName(h.id), h.id, h.payload_bytes);
    if (h.id == kServerInfo) {
      const ServerInfo i = parseServerInfo(payload, h.payload_bytes);
      say("  app '%s' %s, NatNet %s", i.app_name.c_str(), i.app_version.str().c_str(),
          i.natnet_version.str().c_str());
      if (i.natnet_version.atLeast(3, 0)) {
        say(", clock %llu Hz, data port %u, %s %u.%u.%u.%u",
            static_cast<unsigned long long>(i.clock_frequency), i.data_port,
            i.multicast ? "multicast" : "unicast", i.multicast_group[0], i.multicast_group[1],
            i.multicast_group[2], i.multicast_group[3]);
      }
      say("\n");
      if (!s.version.known() && supported(i.natnet_version)) s.version = i.natnet_version;
      s.clock_hz = i.clock_frequency;
    } else if (h.id == kModelDef || h.id == kFrameOfData) {
      if (!s.version.known()) {
        say("  (no SERVERINFO yet: give --version)\n");
        return;
      }
      if (h.id == kModelDef) {
        const ModelDefinitions d = parseModelDefinitions(payload, h.payload_bytes, s.version);
        for (const auto& b : d.rigid_bodies) {
          s.names[b.id] = b.name;
          say("  rigid body '%s' id %d parent %d, %zu markers\n", b.name.c_str(), b.id, b.parent_id,
              b.markers.size());
        }
        for (const auto& m : d.marker_sets) {
          say("  marker set '%s', %zu markers\n", m.name.c_str(), m.markers.size());
        }
        if (d.skipped) say("  %d other descriptions\n", d.skipped);
      } else {
        const FrameOfData f = parseFrame(payload, h.payload_bytes, s.version);
        say("  frame %d, timestamp %.4f s", f.frame, f.timestamp);
        if (s.clock_hz && f.transmit >= f.mid_exposure) {
          say(", latency %.3f ms",
              1e3 * static_cast<double>(f.transmit - f.mid_exposure) / s.clock_hz);
        }
        say(", %zu labeled markers%s\n", f.labeled_markers.size(),
            f.modelsChanged() ? ", models changed" : "");
        for (const auto& b : f.rigid_bodies) {
          const auto it = s.names.find(b.id);
          say("  body %d%s%s%s pos (%.6f, %.6f, %.6f) quat (%.6f, %.6f, %.6f, %.6f)%s\n", b.id,
              it != s.names.end() ? " '" : "", it != s.names.end() ? it->second.c_str() : "",
              it != s.names.end() ? "'" : "", b.position[0], b.position[1], b.position[2],
              b.orientation[0], b.orientation[1], b.orientation[2], b.orientation[3],
              b.tracking_valid ? "" : " NOT TRACKED");
        }
      }
    }
  } catch (const ParseError& e) {
    ++s.malformed;
    std::printf("%s malformed: %s\n", where.c_str(), e.what());
  }
}

}  // namespace

int main(int argc, char** argv) {
  State s;
  std::vector<std::string> files;
  prismbot::CommandLine cl(
      "usage: natnet_dump [--version X.Y] [--frames-only] FILE.bin|FILE.pcapng...\n"
      "Decodes NatNet packets; the version comes from a SERVERINFO in the input\n"
      "or from --version.\n");
  cl.option("--version", [&](const std::string& v) { s.version = parseVersion(v); })
      .flag("--frames-only", [&] { s.frames_only = true; })
      .positional([&](const std::string& v) { files.push_back(v); });
  try {
    if (!cl.parse(argc, argv)) return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "natnet_dump: %s\n", e.what());
    return 2;
  }
  if (files.empty()) {
    std::fprintf(stderr, "natnet_dump: no input (see --help)\n");
    return 2;
  }
  for (const std::string& f : files) {
    try {
      if (f.size() > 7 && f.compare(f.size() - 7, 7, ".pcapng") == 0) {
        for (const UdpDatagram& d : readPcapngUdp(f)) {
          char where[96];
          std::snprintf(where, sizeof where, "%.6f %s:%u -> %s:%u", d.time,
                        ipString(d.src_ip).c_str(), d.src_port, ipString(d.dst_ip).c_str(),
                        d.dst_port);
          dump(d.payload.data(), d.payload.size(), where, s);
        }
      } else {
        std::ifstream in(f, std::ios::binary);
        if (!in) throw ParseError("cannot open " + f);
        const Bytes b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        dump(b.data(), b.size(), f, s);
      }
    } catch (const ParseError& e) {
      std::fprintf(stderr, "natnet_dump: %s\n", e.what());
      return 1;
    }
  }
  return s.malformed ? 1 : 0;
}
