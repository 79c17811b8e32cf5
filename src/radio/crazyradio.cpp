#include "prismbot/radio/crazyradio.h"

#include <cstdio>

namespace prismbot {
namespace radio {

Crazyradio::Crazyradio(std::unique_ptr<UsbTransport> usb) : usb_(std::move(usb)) {
  if (firmware() < kMinFirmwareVersion) {
    char b[160];
    std::snprintf(b, sizeof b,
                  "%s: firmware %.2f is older than %.1f; update the dongle (cfloader or the "
                  "Crazyradio firmware guide)",
                  usb_->info().describe().c_str(), firmware(), kMinFirmwareVersion);
    throw UsbError(UsbErrorKind::Io, b);
  }
}

void Crazyradio::request(VendorRequest r, std::uint16_t value, const Bytes& data) {
  usb_->controlOut(static_cast<std::uint8_t>(r), value, data, kTimeoutMs);
}

void Crazyradio::configure(const RadioSettings& s) {
  const bool all = !configured_;
  if (all || s.rate != current_.rate) {
    request(VendorRequest::SetDataRate, static_cast<std::uint16_t>(s.rate));
  }
  if (all || s.channel != current_.channel) {
    request(VendorRequest::SetRadioChannel, static_cast<std::uint16_t>(s.channel));
  }
  if (all) request(VendorRequest::SetContCarrier, 0);
  if (all || s.address != current_.address) {
    request(VendorRequest::SetRadioAddress, 0, Bytes(s.address.begin(), s.address.end()));
  }
  if (all || s.power != current_.power) {
    request(VendorRequest::SetRadioPower, static_cast<std::uint16_t>(s.power));
  }
  if (all || s.retries != current_.retries) {
    request(VendorRequest::SetRadioArc, static_cast<std::uint16_t>(s.retries));
  }
  if (all || s.ack_payload_bytes != current_.ack_payload_bytes) {
    request(VendorRequest::SetRadioArd, static_cast<std::uint16_t>(0x80 + s.ack_payload_bytes));
  }
  if (all) request(VendorRequest::AckEnable, 1);
  current_ = s;
  configured_ = true;
}

Reply Crazyradio::send(const Bytes& packet) {
  if (packet.empty() || packet.size() > 32) {
    throw UsbError(UsbErrorKind::Io,
                   "a radio packet is 1..32 bytes, not " + std::to_string(packet.size()));
  }
  usb_->bulkOut(packet, kTimeoutMs);
  const Bytes in = usb_->bulkIn(64, kTimeoutMs);
  if (in.empty()) throw UsbError(UsbErrorKind::Io, "empty reply from the dongle");
  Reply r;
  r.status = in[0];
  r.ack = decodeStatus(in[0]);
  r.payload.assign(in.begin() + 1, in.end());
  return r;
}

}  // namespace radio
}  // namespace prismbot
