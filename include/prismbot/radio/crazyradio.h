// A Crazyradio PA over a UsbTransport: the firmware check, the init sequence,
// the vendor requests that set channel, address, rate, power and retries
// (sent only when they change), and one packet out with its decoded reply.
#pragma once

#include <memory>

#include "prismbot/radio/radio_config.h"
#include "prismbot/radio/usb_transport.h"

namespace prismbot {
namespace radio {

// Vendor request codes (docs/protocols.md 3).
enum class VendorRequest : std::uint8_t {
  SetRadioChannel = 0x01,
  SetRadioAddress = 0x02,
  SetDataRate = 0x03,
  SetRadioPower = 0x04,
  SetRadioArd = 0x05,
  SetRadioArc = 0x06,
  AckEnable = 0x10,
  SetContCarrier = 0x20,
};

struct Reply {
  std::uint8_t status = 0;  // raw status byte
  AckStatus ack;
  Bytes payload;  // the ack payload (downlink data), may be empty
};

class Crazyradio {
 public:
  static constexpr int kTimeoutMs = 100;

  // Throws UsbError(Io) when the dongle's firmware is older than 0.3.
  explicit Crazyradio(std::unique_ptr<UsbTransport> usb);

  const DongleInfo& info() const { return usb_->info(); }
  double firmware() const { return firmwareVersion(usb_->info().bcd_device); }

  // The first call sends the whole init sequence (data rate, channel, carrier
  // off, address, power, ARC, ARD, ack on); later calls send only what changed.
  void configure(const RadioSettings& s);
  // One packet (1..32 bytes) out, the reply in. Throws UsbError.
  Reply send(const Bytes& packet);

 private:
  void request(VendorRequest r, std::uint16_t value, const Bytes& data = {});

  std::unique_ptr<UsbTransport> usb_;
  bool configured_ = false;
  RadioSettings current_;
};

}  // namespace radio
}  // namespace prismbot
