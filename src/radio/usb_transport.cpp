// The parts of the USB seam every implementation shares (no libusb here).
#include "prismbot/radio/usb_transport.h"

#include <cstdio>

namespace prismbot {
namespace radio {

const char* toString(UsbErrorKind kind) {
  switch (kind) {
    case UsbErrorKind::NotFound:
      return "not found";
    case UsbErrorKind::AccessDenied:
      return "access denied";
    case UsbErrorKind::Busy:
      return "busy";
    case UsbErrorKind::Disconnected:
      return "disconnected";
    case UsbErrorKind::Timeout:
      return "timeout";
    case UsbErrorKind::Io:
      return "I/O error";
  }
  return "?";
}

std::string DongleInfo::describe() const {
  char b[128];
  std::snprintf(b, sizeof b, "Crazyradio on bus %d device %d (firmware %x.%x)", bus, device,
                bcd_device >> 8, bcd_device & 0xFF);
  std::string s = b;
  if (!serial.empty()) s += ", serial " + serial;
  return s;
}

std::string DongleSelector::describe() const {
  return serial.empty() ? "Crazyradio #" + std::to_string(index) : "Crazyradio serial " + serial;
}

}  // namespace radio
}  // namespace prismbot
