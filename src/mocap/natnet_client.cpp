#include "prismbot/mocap/natnet_client.h"

#include <arpa/inet.h>

namespace prismbot {
namespace mocap {

using namespace natnet;

NatNetSession::NatNetSession(const std::string& configured_version, Logger log)
    : log_(std::move(log)) {
  if (!configured_version.empty()) {
    version_ = parseVersion(configured_version);
    version_fixed_ = true;
  }
}

std::string NatNetSession::nameOf(int id) const {
  const auto it = names_.find(id);
  return it == names_.end() ? std::string() : it->second;
}

std::string NatNetSession::lastError() const {
  std::lock_guard<std::mutex> lock(error_mutex_);
  return last_error_;
}

Bytes NatNetSession::connectPacket() {
  ByteWriter w;
  w.fixedString("prismbot", 256);
  for (int x : {0, 0, 0, 0, 3, 1, 0, 0}) w.put<std::uint8_t>(static_cast<std::uint8_t>(x));
  return encodePacket(kConnect, w.data());
}

Bytes NatNetSession::discoveryPacket() {
  Bytes p = connectPacket();
  p[0] = kDiscovery;
  return p;
}

Bytes NatNetSession::requestModelsPacket() { return encodePacket(kRequestModelDef, {}); }
Bytes NatNetSession::keepAlivePacket() { return encodePacket(kKeepAlive, {}); }

void NatNetSession::handle(const std::uint8_t* data, std::size_t size, double arrival_s,
                           const PoseSink& sink) {
  ++counters_.datagrams;
  try {
    if (size > kMaxPacket) throw ParseError("datagram of " + std::to_string(size) + " bytes");
    const Header h = parseHeader(data, size);
    const std::uint8_t* payload = data + 4;
    switch (h.id) {
      case kServerInfo: {
        info_ = parseServerInfo(payload, h.payload_bytes);
        if (!version_fixed_) {
          if (!supported(info_.natnet_version)) {
            throw ParseError("server speaks NatNet " + info_.natnet_version.str() +
                             ", not 2.5 to 4.x");
          }
          version_ = info_.natnet_version;
        }
        if (!have_info_) {
          logTo(log_, LogLevel::Info,
                "NatNet server '" + info_.app_name + "' " + info_.app_version.str() + ", NatNet " +
                    info_.natnet_version.str() + " (parsing as " + version_.str() + ")");
        }
        have_info_ = true;
        break;
      }
      case kModelDef: {
        if (!version_.known()) {
          ++counters_.not_ready;
          break;
        }
        const ModelDefinitions d = parseModelDefinitions(payload, h.payload_bytes, version_);
        names_.clear();
        for (const auto& b : d.rigid_bodies) names_[b.id] = b.name;
        have_models_ = true;
        std::string list;
        for (const auto& [id, name] : names_) list += " " + name + " (" + std::to_string(id) + ")";
        logTo(log_, LogLevel::Info, "rigid bodies:" + list);
        break;
      }
      case kFrameOfData:
        frame(payload, h.payload_bytes, arrival_s, sink);
        break;
      default:
        break;  // echo responses, message strings: nothing to do
    }
  } catch (const ParseError& e) {
    ++counters_.malformed;
    std::lock_guard<std::mutex> lock(error_mutex_);
    last_error_ = e.what();
  }
}

void NatNetSession::frame(const std::uint8_t* p, std::size_t n, double arrival_s,
                          const PoseSink& sink) {
  if (!version_.known()) {  // no server info yet and no configured version
    ++counters_.not_ready;
    return;
  }
  const FrameOfData f = parseFrame(p, n, version_);
  ++counters_.frames;
  if (f.modelsChanged()) models_changed_ = true;
  double stamp = 0;
  if (version_.atLeast(3, 0) && info_.clock_frequency > 0) {
    const double hz = static_cast<double>(info_.clock_frequency);
    clock_.observe(static_cast<double>(f.transmit) / hz, arrival_s);
    stamp = clock_.toLocal(static_cast<double>(f.mid_exposure) / hz);
  } else if (version_.atLeast(2, 6)) {
    clock_.observe(f.timestamp, arrival_s);
    stamp = clock_.toLocal(f.timestamp);
  } else {
    stamp = arrival_s;  // a 2.5 frame carries no timestamp
  }
  for (const RigidBody& b : f.rigid_bodies) {
    if (!b.tracking_valid) {
      ++counters_.untracked;
      continue;
    }
    BodyPose pose;
    pose.id = b.id;
    pose.name = nameOf(b.id);
    for (int i = 0; i < 3; ++i) pose.position[i] = b.position[i];
    for (int i = 0; i < 4; ++i) pose.orientation[i] = b.orientation[i];
    pose.stamp_s = stamp;
    pose.arrival_s = arrival_s;
    pose.latency_s = arrival_s - stamp;
    if (!plausible(pose)) {
      ++counters_.degenerate;
      continue;
    }
    ++counters_.poses;
    if (sink) sink(pose);
  }
}

NatNetClient::NatNetClient(NatNetClientConfig config, PoseSink sink, Logger log)
    : config_(std::move(config)),
      sink_(std::move(sink)),
      log_(log),
      session_(config_.version, log) {
  // The command socket: requests go out of it, replies (and unicast frames) come back to it.
  command_ = net::udpSocket(config_.local_address, 0, false);
  if (config_.multicast) {
    data_ = net::udpSocket("", config_.data_port, true);
    net::joinMulticast(data_, config_.multicast_group, config_.local_address);
  }
  if (config_.server.empty()) {
    net::enableBroadcast(command_);
  } else {
    server_ = net::address(config_.server, config_.command_port);
    server_known_ = true;
  }
}

NatNetClient::~NatNetClient() { stop(); }

void NatNetClient::start() {
  running_ = true;
  thread_ = std::thread(&NatNetClient::run, this);
}

void NatNetClient::stop() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
}

std::string NatNetClient::serverAddress() const {
  std::lock_guard<std::mutex> lock(server_mutex_);
  return server_known_ ? net::toString(server_) : std::string("(discovering)");
}

void NatNetClient::send(const Bytes& packet) {
  std::lock_guard<std::mutex> lock(server_mutex_);
  try {
    if (server_known_) {
      net::sendTo(command_, packet, server_);
    } else {
      net::sendTo(command_, packet, net::address("255.255.255.255", config_.command_port));
    }
  } catch (const std::exception& e) {
    logTo(log_, LogLevel::Warn, e.what());
  }
}

bool NatNetClient::fromServer(const net::Datagram& d) {
  std::lock_guard<std::mutex> lock(server_mutex_);
  // Frames come from the server's data port, replies from its command port:
  // the address decides, not the port.
  if (server_known_ && d.from.sin_addr.s_addr == server_.sin_addr.s_addr) return true;
  ++session_.counters().foreign;
  std::string ip = net::toString(d.from);
  ip = ip.substr(0, ip.rfind(':'));
  if (foreign_.size() < 16 || foreign_.count(ip)) ++foreign_[ip];
  return false;
}

std::string NatNetClient::foreignSenders() const {
  std::lock_guard<std::mutex> lock(server_mutex_);
  std::string out;
  for (const auto& [ip, n] : foreign_) {
    out += (out.empty() ? "" : ", ") + ip + " (" + std::to_string(n) + ")";
  }
  return out;
}

void NatNetClient::run() {
  double last_connect = -1e9, last_models = -1e9, last_keepalive = -1e9;
  std::vector<const net::Socket*> sockets{&command_};
  if (data_.valid()) sockets.push_back(&data_);
  net::Datagram d;
  while (running_) {
    const double now = net::wallNow();
    if (!session_.haveServerInfo() && now - last_connect > config_.retry_s) {
      send(server_known_ ? NatNetSession::connectPacket() : NatNetSession::discoveryPacket());
      last_connect = now;
    }
    if (session_.haveServerInfo() && session_.wantModels() && now - last_models > config_.retry_s) {
      send(NatNetSession::requestModelsPacket());
      session_.modelsRequested();
      last_models = now;
    }
    if (!config_.multicast && now - last_keepalive > config_.keepalive_s) {
      send(NatNetSession::keepAlivePacket());
      last_keepalive = now;
    }
    const int which = net::receive(sockets, 50, d);
    if (which < 0) continue;
    if (!server_known_ && which == 0) {
      std::lock_guard<std::mutex> lock(server_mutex_);
      server_ = d.from;
      server_.sin_port = htons(config_.command_port);
      server_known_ = true;
      logTo(log_, LogLevel::Info, "discovered a NatNet server at " + net::toString(server_));
    }
    if (!fromServer(d)) continue;
    session_.handle(d.data.data(), d.data.size(), d.arrival_s, sink_);
  }
}

}  // namespace mocap
}  // namespace prismbot
