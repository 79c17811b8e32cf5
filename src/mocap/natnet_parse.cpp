#include <cstdio>

#include "prismbot/mocap/natnet.h"

namespace prismbot {
namespace mocap {
namespace natnet {

std::string Version::str() const {
  char b[48];
  std::snprintf(b, sizeof b, "%d.%d.%d.%d", major, minor, build, revision);
  return b;
}

Version parseVersion(const std::string& text) {
  Version v;
  int parts[4] = {0, 0, 0, 0};
  char tail = 0;
  const int n =
      std::sscanf(text.c_str(), "%d.%d.%d.%d%c", &parts[0], &parts[1], &parts[2], &parts[3], &tail);
  if (n < 2 || n > 4) {
    throw std::invalid_argument("NatNet version '" + text + "' is not like 3.1 or 4.1.0.0");
  }
  v.major = parts[0];
  v.minor = parts[1];
  v.build = parts[2];
  v.revision = parts[3];
  if (!supported(v)) {
    throw std::invalid_argument("NatNet version " + text + " is not supported (2.5 to 4.x)");
  }
  return v;
}

bool supported(const Version& v) { return v.atLeast(2, 5) && v.major <= 4; }

namespace {

std::array<float, 3> vec3(ByteReader& r, const char* what) {
  return {r.get<float>(what), r.get<float>(what), r.get<float>(what)};
}

// 4.1+: every section count is followed by the section's size in bytes.
struct Section {
  int count = 0;
  std::size_t end = 0;  // 0 when the version has no byte counts
};

Section section(ByteReader& r, const Version& v, const char* what, std::size_t min_each) {
  Section s;
  s.count = r.count(what, min_each);
  if (v.atLeast(4, 1)) {
    const std::int32_t bytes = r.get<std::int32_t>("section byte count");
    if (bytes < 0 || static_cast<std::size_t>(bytes) > r.remaining()) {
      throw ParseError(std::string("bad byte count ") + std::to_string(bytes) + " of " + what +
                       " (" + std::to_string(r.remaining()) + " bytes left)");
    }
    s.end = r.offset() + static_cast<std::size_t>(bytes);
  }
  return s;
}

void endSection(ByteReader& r, const Section& s, const char* what) {
  if (s.end == 0) return;
  if (r.offset() > s.end) {
    throw ParseError(std::string(what) + " overran its byte count");
  }
  r.skip(s.end - r.offset(), what);  // a newer server may append fields
}

RigidBody rigidBody(ByteReader& r, const Version& v) {
  RigidBody b;
  b.id = r.get<std::int32_t>("rigid body id");
  b.position = vec3(r, "rigid body position");
  for (float& q : b.orientation) q = r.get<float>("rigid body orientation");
  if (!v.atLeast(3, 0)) {
    const int markers = r.count("rigid body marker count", 12);
    r.skip(12 * static_cast<std::size_t>(markers), "rigid body marker positions");
    if (v.atLeast(2, 0)) {
      r.skip(4 * static_cast<std::size_t>(markers), "rigid body marker ids");
      r.skip(4 * static_cast<std::size_t>(markers), "rigid body marker sizes");
    }
  }
  if (v.atLeast(2, 0)) b.mean_error = r.get<float>("rigid body mean error");
  if (v.atLeast(2, 6)) b.tracking_valid = r.get<std::int16_t>("rigid body params") & 0x01;
  return b;
}

std::size_t rigidBodyMinBytes(const Version& v) { return v.atLeast(3, 0) ? 38 : 32; }

void skipChannels(ByteReader& r, const char* what) {
  r.get<std::int32_t>(what);  // id
  const int channels = r.count("channel count", 4);
  for (int c = 0; c < channels; ++c) {
    const int frames = r.count("channel frame count", 4);
    r.skip(4 * static_cast<std::size_t>(frames), "channel values");
  }
}

}  // namespace

Header parseHeader(const std::uint8_t* data, std::size_t size) {
  ByteReader r(data, size);
  Header h;
  h.id = r.get<std::uint16_t>("message id");
  h.payload_bytes = r.get<std::uint16_t>("payload size");
  if (h.payload_bytes > r.remaining()) {
    throw ParseError("truncated: header says " + std::to_string(h.payload_bytes) +
                     " payload bytes, the datagram has " + std::to_string(r.remaining()));
  }
  return h;
}

ServerInfo parseServerInfo(const std::uint8_t* payload, std::size_t size) {
  ByteReader r(payload, size);
  ServerInfo s;
  s.app_name = r.fixedString(256, "server name");
  int* app[4] = {&s.app_version.major, &s.app_version.minor, &s.app_version.build,
                 &s.app_version.revision};
  for (int* x : app) *x = r.get<std::uint8_t>("app version");
  int* nn[4] = {&s.natnet_version.major, &s.natnet_version.minor, &s.natnet_version.build,
                &s.natnet_version.revision};
  for (int* x : nn) *x = r.get<std::uint8_t>("NatNet version");
  if (s.natnet_version.atLeast(3, 0) && r.remaining() > 0) {
    s.clock_frequency = r.get<std::uint64_t>("clock frequency");
    s.data_port = r.get<std::uint16_t>("data port");
    s.multicast = r.get<std::uint8_t>("multicast flag") != 0;
    for (auto& g : s.multicast_group) g = r.get<std::uint8_t>("multicast group");
  }
  return s;
}

FrameOfData parseFrame(const std::uint8_t* payload, std::size_t size, const Version& v) {
  if (!supported(v)) throw ParseError("NatNet version " + v.str() + " is not supported");
  ByteReader r(payload, size);
  FrameOfData f;
  f.frame = r.get<std::int32_t>("frame number");

  Section s = section(r, v, "marker set count", 8);
  f.marker_sets = s.count;
  for (int i = 0; i < s.count; ++i) {
    r.cstring("marker set name", 256);
    const int markers = r.count("marker set marker count", 12);
    r.skip(12 * static_cast<std::size_t>(markers), "marker set markers");
  }
  endSection(r, s, "marker sets");

  s = section(r, v, "unlabeled marker count", 12);
  f.unlabeled_markers = s.count;
  r.skip(12 * static_cast<std::size_t>(s.count), "unlabeled markers");
  endSection(r, s, "unlabeled markers");

  s = section(r, v, "rigid body count", rigidBodyMinBytes(v));
  f.rigid_bodies.reserve(static_cast<std::size_t>(s.count));
  for (int i = 0; i < s.count; ++i) f.rigid_bodies.push_back(rigidBody(r, v));
  endSection(r, s, "rigid bodies");

  if (v.atLeast(2, 1)) {
    s = section(r, v, "skeleton count", 8);
    f.skeletons = s.count;
    for (int i = 0; i < s.count; ++i) {
      r.get<std::int32_t>("skeleton id");
      const int bodies = r.count("skeleton rigid body count", rigidBodyMinBytes(v));
      for (int b = 0; b < bodies; ++b) rigidBody(r, v);
    }
    endSection(r, s, "skeletons");
  }
  if (v.atLeast(4, 1)) {  // assets: only their byte count is needed to pass them
    s = section(r, v, "asset count", 12);
    f.assets = s.count;
    r.skip(s.end - r.offset(), "assets");
  }
  if (v.atLeast(2, 3)) {
    const std::size_t each = 20 + (v.atLeast(2, 6) ? 2 : 0) + (v.atLeast(3, 0) ? 4 : 0);
    s = section(r, v, "labeled marker count", each);
    f.labeled_markers.reserve(static_cast<std::size_t>(s.count));
    for (int i = 0; i < s.count; ++i) {
      LabeledMarker m;
      m.id = r.get<std::int32_t>("labeled marker id");
      m.position = vec3(r, "labeled marker position");
      m.size = r.get<float>("labeled marker size");
      if (v.atLeast(2, 6)) m.params = r.get<std::int16_t>("labeled marker params");
      if (v.atLeast(3, 0)) m.residual = r.get<float>("labeled marker residual");
      f.labeled_markers.push_back(m);
    }
    endSection(r, s, "labeled markers");
  }
  if (v.atLeast(2, 9)) {
    s = section(r, v, "force plate count", 8);
    f.force_plates = s.count;
    for (int i = 0; i < s.count; ++i) skipChannels(r, "force plate id");
    endSection(r, s, "force plates");
  }
  if (v.atLeast(2, 11)) {
    s = section(r, v, "device count", 8);
    f.devices = s.count;
    for (int i = 0; i < s.count; ++i) skipChannels(r, "device id");
    endSection(r, s, "devices");
  }
  if (!v.atLeast(3, 0)) f.software_latency = r.get<float>("software latency");
  f.timecode = r.get<std::uint32_t>("timecode");
  f.timecode_sub = r.get<std::uint32_t>("timecode subframe");
  // The timestamp and the frame params exist from 2.6 (f32 in 2.6, f64 from 2.7).
  if (v.atLeast(2, 7)) {
    f.timestamp = r.get<double>("timestamp");
  } else if (v.atLeast(2, 6)) {
    f.timestamp = r.get<float>("timestamp");
  }
  if (v.atLeast(3, 0)) {
    f.mid_exposure = r.get<std::uint64_t>("mid-exposure timestamp");
    f.data_received = r.get<std::uint64_t>("data-received timestamp");
    f.transmit = r.get<std::uint64_t>("transmit timestamp");
  }
  if (v.atLeast(4, 1)) {
    f.precision_seconds = r.get<std::uint32_t>("precision timestamp seconds");
    f.precision_fraction = r.get<std::uint32_t>("precision timestamp fraction");
  }
  if (v.atLeast(2, 6)) f.params = r.get<std::int16_t>("frame params");
  const std::int32_t end = r.get<std::int32_t>("end of data");
  if (end != 0) throw ParseError("end-of-data tag is " + std::to_string(end) + ", not 0");
  return f;
}

ModelDefinitions parseModelDefinitions(const std::uint8_t* payload, std::size_t size,
                                       const Version& v) {
  if (!supported(v)) throw ParseError("NatNet version " + v.str() + " is not supported");
  ByteReader r(payload, size);
  ModelDefinitions d;
  const int n = r.count("description count", 4);
  for (int i = 0; i < n; ++i) {
    const std::int32_t type = r.get<std::int32_t>("description type");
    std::size_t end = 0;
    if (v.atLeast(4, 1)) {
      const std::int32_t bytes = r.get<std::int32_t>("description byte count");
      if (bytes < 0 || static_cast<std::size_t>(bytes) > r.remaining()) {
        throw ParseError("bad description byte count " + std::to_string(bytes));
      }
      end = r.offset() + static_cast<std::size_t>(bytes);
    }
    if (type == 0) {
      MarkerSetDescription m;
      m.name = r.cstring("marker set name", 256);
      const int markers = r.count("marker set marker count", 1);
      for (int k = 0; k < markers; ++k) m.markers.push_back(r.cstring("marker name", 256));
      d.marker_sets.push_back(m);
    } else if (type == 1) {
      RigidBodyDescription b;
      b.name = r.cstring("rigid body name", 256);
      b.id = r.get<std::int32_t>("rigid body id");
      b.parent_id = r.get<std::int32_t>("rigid body parent id");
      b.offset = vec3(r, "rigid body offset");
      if (v.atLeast(3, 0)) {
        const int markers = r.count("rigid body marker count", 16);
        for (int k = 0; k < markers; ++k) b.markers.push_back(vec3(r, "marker offset"));
        for (int k = 0; k < markers; ++k) b.marker_labels.push_back(r.get<std::int32_t>("label"));
        if (v.atLeast(4, 0)) {
          for (int k = 0; k < markers; ++k) b.marker_names.push_back(r.cstring("marker name", 256));
        }
      }
      d.rigid_bodies.push_back(b);
    } else if (end != 0) {
      ++d.skipped;  // skeletons, force plates, devices, cameras, assets
    } else {
      // Before 4.1 a description of another kind cannot be passed without
      // parsing it; the rigid bodies before it are kept.
      ++d.skipped;
      return d;
    }
    if (end != 0) {
      if (r.offset() > end) throw ParseError("description overran its byte count");
      r.skip(end - r.offset(), "description");
    }
  }
  return d;
}

}  // namespace natnet
}  // namespace mocap
}  // namespace prismbot
