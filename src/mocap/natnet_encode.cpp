// Writes NatNet packets in the layout natnet_parse.cpp reads, for any
// supported version: what the test server sends and the round-trip tests use.
#include "prismbot/mocap/natnet.h"

namespace prismbot {
namespace mocap {
namespace natnet {
namespace {

void vec3(ByteWriter& w, const std::array<float, 3>& v) {
  for (float x : v) w.put<float>(x);
}

// A section count; from 4.1 with a byte count patched in by close().
struct SectionWriter {
  ByteWriter& w;
  bool sized;
  std::size_t at = 0;
  SectionWriter(ByteWriter& writer, const Version& v, int count)
      : w(writer), sized(v.atLeast(4, 1)) {
    w.put<std::int32_t>(count);
    if (sized) {
      at = w.size();
      w.put<std::int32_t>(0);
    }
  }
  void close() {
    if (sized) w.patch32(at, static_cast<std::uint32_t>(w.size() - at - 4));
  }
};

void rigidBody(ByteWriter& w, const RigidBody& b, const Version& v) {
  w.put<std::int32_t>(b.id);
  vec3(w, b.position);
  for (float q : b.orientation) w.put<float>(q);
  if (!v.atLeast(3, 0)) w.put<std::int32_t>(0);  // no per-body markers
  if (v.atLeast(2, 0)) w.put<float>(b.mean_error);
  if (v.atLeast(2, 6)) w.put<std::int16_t>(b.tracking_valid ? 0x01 : 0x00);
}

}  // namespace

Bytes encodePacket(std::uint16_t id, const Bytes& payload) {
  ByteWriter w;
  w.put<std::uint16_t>(id);
  w.put<std::uint16_t>(static_cast<std::uint16_t>(payload.size()));
  w.bytes(payload);
  return w.data();
}

Bytes encodeServerInfo(const ServerInfo& s) {
  ByteWriter w;
  w.fixedString(s.app_name, 256);
  for (int x :
       {s.app_version.major, s.app_version.minor, s.app_version.build, s.app_version.revision}) {
    w.put<std::uint8_t>(static_cast<std::uint8_t>(x));
  }
  for (int x : {s.natnet_version.major, s.natnet_version.minor, s.natnet_version.build,
                s.natnet_version.revision}) {
    w.put<std::uint8_t>(static_cast<std::uint8_t>(x));
  }
  if (s.natnet_version.atLeast(3, 0)) {
    w.put<std::uint64_t>(s.clock_frequency);
    w.put<std::uint16_t>(s.data_port);
    w.put<std::uint8_t>(s.multicast ? 1 : 0);
    for (auto g : s.multicast_group) w.put<std::uint8_t>(g);
  }
  return encodePacket(kServerInfo, w.data());
}

Bytes encodeFrame(const FrameOfData& f, const Version& v) {
  ByteWriter w;
  w.put<std::int32_t>(f.frame);
  SectionWriter(w, v, 0).close();  // marker sets
  SectionWriter(w, v, 0).close();  // unlabeled markers
  SectionWriter bodies(w, v, static_cast<int>(f.rigid_bodies.size()));
  for (const RigidBody& b : f.rigid_bodies) rigidBody(w, b, v);
  bodies.close();
  if (v.atLeast(2, 1)) SectionWriter(w, v, 0).close();  // skeletons
  if (v.atLeast(4, 1)) SectionWriter(w, v, 0).close();  // assets
  if (v.atLeast(2, 3)) {
    SectionWriter markers(w, v, static_cast<int>(f.labeled_markers.size()));
    for (const LabeledMarker& m : f.labeled_markers) {
      w.put<std::int32_t>(m.id);
      vec3(w, m.position);
      w.put<float>(m.size);
      if (v.atLeast(2, 6)) w.put<std::int16_t>(m.params);
      if (v.atLeast(3, 0)) w.put<float>(m.residual);
    }
    markers.close();
  }
  if (v.atLeast(2, 9)) SectionWriter(w, v, 0).close();   // force plates
  if (v.atLeast(2, 11)) SectionWriter(w, v, 0).close();  // devices
  if (!v.atLeast(3, 0)) w.put<float>(f.software_latency);
  w.put<std::uint32_t>(f.timecode);
  w.put<std::uint32_t>(f.timecode_sub);
  if (v.atLeast(2, 7)) {
    w.put<double>(f.timestamp);
  } else if (v.atLeast(2, 6)) {
    w.put<float>(static_cast<float>(f.timestamp));
  }
  if (v.atLeast(3, 0)) {
    w.put<std::uint64_t>(f.mid_exposure);
    w.put<std::uint64_t>(f.data_received);
    w.put<std::uint64_t>(f.transmit);
  }
  if (v.atLeast(4, 1)) {
    w.put<std::uint32_t>(f.precision_seconds);
    w.put<std::uint32_t>(f.precision_fraction);
  }
  if (v.atLeast(2, 6)) w.put<std::int16_t>(f.params);
  w.put<std::int32_t>(0);  // end of data
  return encodePacket(kFrameOfData, w.data());
}

Bytes encodeModelDefinitions(const ModelDefinitions& d, const Version& v) {
  ByteWriter w;
  w.put<std::int32_t>(static_cast<std::int32_t>(d.marker_sets.size() + d.rigid_bodies.size()));
  auto begin = [&](int type) {
    w.put<std::int32_t>(type);
    std::size_t at = 0;
    if (v.atLeast(4, 1)) {
      at = w.size();
      w.put<std::int32_t>(0);
    }
    return at;
  };
  auto end = [&](std::size_t at) {
    if (at) w.patch32(at, static_cast<std::uint32_t>(w.size() - at - 4));
  };
  for (const MarkerSetDescription& m : d.marker_sets) {
    const std::size_t at = begin(0);
    w.cstring(m.name);
    w.put<std::int32_t>(static_cast<std::int32_t>(m.markers.size()));
    for (const std::string& name : m.markers) w.cstring(name);
    end(at);
  }
  for (const RigidBodyDescription& b : d.rigid_bodies) {
    const std::size_t at = begin(1);
    w.cstring(b.name);
    w.put<std::int32_t>(b.id);
    w.put<std::int32_t>(b.parent_id);
    vec3(w, b.offset);
    if (v.atLeast(3, 0)) {
      w.put<std::int32_t>(static_cast<std::int32_t>(b.markers.size()));
      for (const auto& m : b.markers) vec3(w, m);
      for (std::size_t k = 0; k < b.markers.size(); ++k) {
        w.put<std::int32_t>(k < b.marker_labels.size() ? b.marker_labels[k] : 0);
      }
      if (v.atLeast(4, 0)) {
        for (std::size_t k = 0; k < b.markers.size(); ++k) {
          w.cstring(k < b.marker_names.size() ? b.marker_names[k] : "");
        }
      }
    }
    end(at);
  }
  return encodePacket(kModelDef, w.data());
}

}  // namespace natnet
}  // namespace mocap
}  // namespace prismbot
