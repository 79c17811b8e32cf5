#include "prismbot/mocap/vrpn_client.h"

#include <algorithm>

namespace prismbot {
namespace mocap {

void VrpnSession::reset() {
  cookie_seen_ = false;
  buffer_.clear();
  senders_.clear();
  types_.clear();
}

void VrpnSession::feed(const std::uint8_t* data, std::size_t size, double arrival_s,
                       const PoseSink& sink) {
  buffer_.insert(buffer_.end(), data, data + size);
  if (!cookie_seen_) {
    if (buffer_.size() < vrpn::kCookieSize) return;
    vrpn::checkCookie(buffer_.data(), buffer_.size());
    buffer_.erase(buffer_.begin(), buffer_.begin() + vrpn::kCookieSize);
    cookie_seen_ = true;
  }
  for (const vrpn::Message& m : vrpn::takeMessages(buffer_)) {
    ++counters_.datagrams;
    try {
      if (m.type == vrpn::kSenderDescription) {
        senders_[m.sender] = vrpn::parseDescription(m.payload);
        continue;
      }
      if (m.type == vrpn::kTypeDescription) {
        types_[m.sender] = vrpn::parseDescription(m.payload);
        continue;
      }
      if (m.type < 0) continue;  // UDP, log and disconnect descriptions
      const auto type = types_.find(m.type);
      if (type == types_.end() || type->second != vrpn::kPosQuatType) continue;
      const vrpn::TrackerPose t = vrpn::parsePosQuat(m.payload);
      ++counters_.frames;
      BodyPose p;
      const auto sender = senders_.find(m.sender);
      p.name = sender == senders_.end() ? std::string() : sender->second;
      p.position = t.position;
      p.orientation = t.orientation;
      if (server_clock_) {
        p.stamp_s = m.time();
      } else {
        clock_.observe(m.time(), arrival_s);
        p.stamp_s = clock_.toLocal(m.time());
      }
      p.arrival_s = arrival_s;
      p.latency_s = arrival_s - p.stamp_s;
      if (!plausible(p)) {
        ++counters_.degenerate;
        continue;
      }
      ++counters_.poses;
      if (sink) sink(p);
    } catch (const ParseError&) {
      ++counters_.malformed;
    }
  }
}

VrpnClient::VrpnClient(VrpnClientConfig config, PoseSink sink, Logger log)
    : config_(std::move(config)),
      sink_(std::move(sink)),
      log_(std::move(log)),
      session_(config_.use_server_clock) {}

VrpnClient::~VrpnClient() { stop(); }

void VrpnClient::start() {
  running_ = true;
  thread_ = std::thread(&VrpnClient::run, this);
}

void VrpnClient::stop() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
}

std::string VrpnClient::lastError() const {
  std::lock_guard<std::mutex> lock(error_mutex_);
  return last_error_;
}

net::Socket VrpnClient::connect() {
  if (!config_.udp_callback) return net::tcpConnect(config_.server, config_.port, 1000);
  // The server connects back: listen, then send the "lob" "<ip> <port>\0" by UDP.
  // Without a configured address, the one of the interface that routes to
  // the server: the address the server can reach us at (127.0.0.1 only when
  // the server is on this machine).
  const std::string me = config_.local_address.empty()
                             ? net::localAddressTowards(config_.server, config_.port)
                             : config_.local_address;
  net::Socket listener = net::tcpListen(config_.local_address, 0);
  const std::string lob = me + " " + std::to_string(net::localPort(listener));
  std::vector<std::uint8_t> datagram(lob.begin(), lob.end());
  datagram.push_back(0);
  net::Socket udp = net::udpSocket(config_.local_address, 0, false);
  net::sendTo(udp, datagram, net::address(config_.server, config_.port));
  net::Socket s = net::tcpAccept(listener, 2000);
  if (!s.valid()) throw std::runtime_error("the VRPN server did not connect back to " + lob);
  return s;
}

void VrpnClient::run() {
  bool first = true;
  while (running_) {
    try {
      net::Socket s = connect();
      session_.reset();
      // Our cookie, then the names we use, as a VRPN remote does.
      vrpn::Bytes hello = vrpn::cookie();
      const double now = net::wallNow();
      std::int32_t id = 0;
      for (const std::string& t : config_.trackers) {
        const vrpn::Bytes d = vrpn::encodeDescription(vrpn::kSenderDescription, id++, t, now);
        hello.insert(hello.end(), d.begin(), d.end());
      }
      const vrpn::Bytes type =
          vrpn::encodeDescription(vrpn::kTypeDescription, 0, vrpn::kPosQuatType, now);
      hello.insert(hello.end(), type.begin(), type.end());
      net::sendAll(s, hello);
      connected_ = true;
      {
        std::lock_guard<std::mutex> lock(error_mutex_);
        last_error_.clear();  // the error was the last connection's, not this one's
      }
      if (!first) ++session_.counters().reconnects;
      first = false;
      logTo(log_, LogLevel::Info,
            "connected to the VRPN server " + config_.server + ":" + std::to_string(config_.port));
      std::vector<std::uint8_t> chunk;
      while (running_) {
        chunk.clear();
        if (!net::receiveSome(s, chunk, 100))
          throw std::runtime_error("the server closed the connection");
        if (!chunk.empty()) session_.feed(chunk.data(), chunk.size(), net::wallNow(), sink_);
      }
    } catch (const std::exception& e) {
      const bool was = connected_.exchange(false);
      {
        std::lock_guard<std::mutex> lock(error_mutex_);
        if (was || last_error_ != e.what()) {
          logTo(log_, LogLevel::Warn, std::string("VRPN: ") + e.what() + "; retrying");
        }
        last_error_ = e.what();
      }
      const auto until = net::wallNow() + config_.retry_s;
      while (running_ && net::wallNow() < until) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
    }
  }
}

}  // namespace mocap
}  // namespace prismbot
