// The hardware seam: one opened Crazyradio as three USB operations. The live
// implementation (libusb_transport.cpp) is the only file that includes
// libusb.h; tests use a scripted fake, and the emulated dongle (umockdev)
// exercises the live one.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "prismbot/common/logging.h"
#include "prismbot/radio/crtp.h"

namespace prismbot {
namespace radio {

constexpr std::uint16_t kCrazyradioVendor = 0x1915;
constexpr std::uint16_t kCrazyradioProduct = 0x7777;

enum class UsbErrorKind {
  NotFound,      // no dongle matches
  AccessDenied,  // found but the user may not open it: the udev rule is missing
  Busy,          // another program holds the interface
  Disconnected,  // unplugged while in use
  Timeout,       // a transfer took longer than its limit
  Io,            // any other transfer failure
};
const char* toString(UsbErrorKind kind);

class UsbError : public std::runtime_error {
 public:
  UsbError(UsbErrorKind kind, const std::string& what) : std::runtime_error(what), kind_(kind) {}
  UsbErrorKind kind() const { return kind_; }

 private:
  UsbErrorKind kind_;
};

struct DongleInfo {
  int bus = 0;
  int device = 0;
  std::uint16_t bcd_device = 0;
  std::string serial;            // empty unless the dongle was chosen by serial
  std::string describe() const;  // "Crazyradio on bus 1 device 2 (firmware 99.55)"
};

// Which dongle: by serial when one is given, else the index-th Crazyradio in
// bus/device order (the order the reference client uses).
struct DongleSelector {
  int index = 0;
  std::string serial;
  bool operator<(const DongleSelector& o) const {
    return serial != o.serial ? serial < o.serial : index < o.index;
  }
  std::string describe() const;
};

class UsbTransport {
 public:
  virtual ~UsbTransport() = default;
  virtual const DongleInfo& info() const = 0;
  // Vendor control OUT request (bmRequestType 0x40, wIndex 0).
  virtual void controlOut(std::uint8_t request, std::uint16_t value, const Bytes& data,
                          int timeout_ms) = 0;
  virtual void bulkOut(const Bytes& data, int timeout_ms) = 0;
  virtual Bytes bulkIn(int max_length, int timeout_ms) = 0;
};

using TransportOpener = std::function<std::unique_ptr<UsbTransport>(const DongleSelector&)>;

// The live opener (libusb). Throws UsbError; an AccessDenied message names the
// udev rule the package ships.
std::unique_ptr<UsbTransport> openLibusbCrazyradio(const DongleSelector& which, const Logger& log);
TransportOpener libusbOpener(const Logger& log);

// The udev rule file installed with the package, for error messages.
extern const char* const kUdevRuleHint;

}  // namespace radio
}  // namespace prismbot
