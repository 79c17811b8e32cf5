// The only file that includes libusb.h.
#include <libusb-1.0/libusb.h>

#include <algorithm>
#include <cstdio>

#include "prismbot/radio/radio_config.h"
#include "prismbot/radio/usb_transport.h"

namespace prismbot {
namespace radio {

const char* const kUdevRuleHint =
    "install the udev rule the package ships: sudo cp $(rospack find prismbot)/udev/"
    "99-crazyradio.rules /etc/udev/rules.d/ && sudo udevadm control --reload-rules && "
    "sudo udevadm trigger, add yourself to the plugdev group, then replug the dongle";

namespace {

UsbErrorKind kindOf(int code) {
  switch (code) {
    case LIBUSB_ERROR_ACCESS:
      return UsbErrorKind::AccessDenied;
    case LIBUSB_ERROR_BUSY:
      return UsbErrorKind::Busy;
    case LIBUSB_ERROR_NO_DEVICE:
      return UsbErrorKind::Disconnected;
    case LIBUSB_ERROR_NOT_FOUND:
      return UsbErrorKind::NotFound;
    case LIBUSB_ERROR_TIMEOUT:
      return UsbErrorKind::Timeout;
    default:
      return UsbErrorKind::Io;
  }
}

[[noreturn]] void fail(int code, const std::string& what) {
  throw UsbError(kindOf(code), what + ": " + libusb_error_name(code));
}

struct ContextDeleter {
  void operator()(libusb_context* c) const { libusb_exit(c); }
};
using Context = std::unique_ptr<libusb_context, ContextDeleter>;

class LibusbTransport : public UsbTransport {
 public:
  LibusbTransport(Context context, libusb_device_handle* handle, DongleInfo info)
      : context_(std::move(context)), handle_(handle), info_(std::move(info)) {}
  ~LibusbTransport() override {
    libusb_release_interface(handle_, 0);
    libusb_close(handle_);
  }

  const DongleInfo& info() const override { return info_; }

  void controlOut(std::uint8_t request, std::uint16_t value, const Bytes& data,
                  int timeout_ms) override {
    Bytes copy = data;  // libusb takes a non-const buffer
    const int r = libusb_control_transfer(
        handle_, LIBUSB_REQUEST_TYPE_VENDOR | LIBUSB_RECIPIENT_DEVICE | LIBUSB_ENDPOINT_OUT,
        request, value, 0, copy.empty() ? nullptr : copy.data(),
        static_cast<std::uint16_t>(copy.size()), static_cast<unsigned>(timeout_ms));
    if (r < 0) {
      char b[64];
      std::snprintf(b, sizeof b, "vendor request 0x%02x value %u", request, value);
      fail(r, b);
    }
  }

  void bulkOut(const Bytes& data, int timeout_ms) override {
    Bytes copy = data;
    int sent = 0;
    const int r = libusb_bulk_transfer(handle_, 0x01, copy.data(), static_cast<int>(copy.size()),
                                       &sent, static_cast<unsigned>(timeout_ms));
    if (r < 0) fail(r, "bulk OUT of [" + toHex(data) + "]");
    if (sent != static_cast<int>(data.size())) {
      throw UsbError(UsbErrorKind::Io, "bulk OUT sent " + std::to_string(sent) + " of " +
                                           std::to_string(data.size()) + " bytes");
    }
  }

  Bytes bulkIn(int max_length, int timeout_ms) override {
    Bytes buffer(static_cast<std::size_t>(max_length));
    int got = 0;
    const int r = libusb_bulk_transfer(handle_, 0x81, buffer.data(), max_length, &got,
                                       static_cast<unsigned>(timeout_ms));
    if (r < 0) fail(r, "bulk IN");
    buffer.resize(static_cast<std::size_t>(got));
    return buffer;
  }

 private:
  Context context_;
  libusb_device_handle* handle_;
  DongleInfo info_;
};

std::string readSerial(libusb_device_handle* h, const libusb_device_descriptor& d) {
  if (d.iSerialNumber == 0) return "";
  unsigned char text[128];
  const int n = libusb_get_string_descriptor_ascii(h, d.iSerialNumber, text, sizeof text);
  return n > 0 ? std::string(reinterpret_cast<char*>(text), static_cast<std::size_t>(n)) : "";
}

}  // namespace

std::unique_ptr<UsbTransport> openLibusbCrazyradio(const DongleSelector& which, const Logger& log) {
  libusb_context* raw = nullptr;
  const int init = libusb_init(&raw);
  if (init < 0) fail(init, "libusb_init (can this user read /dev/bus/usb and /sys/bus/usb?)");
  Context context(raw);

  libusb_device** list = nullptr;
  const ssize_t n = libusb_get_device_list(context.get(), &list);
  if (n < 0) fail(static_cast<int>(n), "listing USB devices");
  struct Candidate {
    libusb_device* device;
    libusb_device_descriptor descriptor;
    int bus, address;
  };
  std::vector<Candidate> radios;
  for (ssize_t i = 0; i < n; ++i) {
    libusb_device_descriptor d;
    if (libusb_get_device_descriptor(list[i], &d) != 0) continue;
    if (d.idVendor != kCrazyradioVendor || d.idProduct != kCrazyradioProduct) continue;
    radios.push_back(
        {list[i], d, libusb_get_bus_number(list[i]), libusb_get_device_address(list[i])});
  }
  std::sort(radios.begin(), radios.end(), [](const Candidate& a, const Candidate& b) {
    return a.bus != b.bus ? a.bus < b.bus : a.address < b.address;
  });

  libusb_device_handle* handle = nullptr;
  DongleInfo info;
  std::string problems;
  for (std::size_t i = 0; i < radios.size() && !handle; ++i) {
    if (which.serial.empty() && static_cast<int>(i) != which.index) continue;
    const Candidate& c = radios[i];
    libusb_device_handle* h = nullptr;
    const int r = libusb_open(c.device, &h);
    char where[64];
    std::snprintf(where, sizeof where, "/dev/bus/usb/%03d/%03d", c.bus, c.address);
    if (r < 0) {
      libusb_free_device_list(list, 1);
      if (r == LIBUSB_ERROR_ACCESS) {
        throw UsbError(UsbErrorKind::AccessDenied,
                       std::string("permission denied opening the Crazyradio at ") + where + ": " +
                           kUdevRuleHint);
      }
      fail(r, std::string("opening the Crazyradio at ") + where);
    }
    info = DongleInfo{c.bus, c.address, c.descriptor.bcdDevice, ""};
    if (!which.serial.empty()) {
      info.serial = readSerial(h, c.descriptor);
      if (info.serial != which.serial) {
        problems += " " + std::string(where) + " has serial '" + info.serial + "';";
        libusb_close(h);
        continue;
      }
    }
    handle = h;
  }
  libusb_free_device_list(list, 1);
  if (!handle) {
    throw UsbError(UsbErrorKind::NotFound, "no " + which.describe() + " (USB " +
                                               "1915:7777): " + std::to_string(radios.size()) +
                                               " Crazyradio(s) present;" + problems +
                                               " is the dongle plugged in?");
  }

  int config = 0;
  if (libusb_get_configuration(handle, &config) == 0 && config != 1) {
    const int r = libusb_set_configuration(handle, 1);
    if (r < 0) {
      libusb_close(handle);
      fail(r, "setting configuration 1 on " + info.describe());
    }
  }
  const int claimed = libusb_claim_interface(handle, 0);
  if (claimed < 0) {
    libusb_close(handle);
    if (claimed == LIBUSB_ERROR_BUSY) {
      throw UsbError(UsbErrorKind::Busy, info.describe() +
                                             " is in use by another program (cfclient, "
                                             "another driver?)");
    }
    fail(claimed, "claiming interface 0 of " + info.describe());
  }
  logTo(log, LogLevel::Info, "opened " + info.describe());
  return std::make_unique<LibusbTransport>(std::move(context), handle, info);
}

TransportOpener libusbOpener(const Logger& log) {
  return [log](const DongleSelector& which) { return openLibusbCrazyradio(which, log); };
}

}  // namespace radio
}  // namespace prismbot
