// Bounds-checked little- and big-endian reading and writing of wire formats.
// Every read checks its length first and throws ParseError naming the field,
// the offset and the packet's size: a malformed datagram never reads past its
// end.
#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace prismbot {
namespace mocap {

class ParseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size, bool big_endian = false)
      : data_(data), size_(size), big_(big_endian) {}

  std::size_t offset() const { return pos_; }
  std::size_t size() const { return size_; }
  std::size_t remaining() const { return size_ - pos_; }

  void need(std::size_t n, const char* what) const {
    if (n > remaining()) {
      throw ParseError(std::string("truncated: ") + what + " needs " + std::to_string(n) +
                       " bytes at offset " + std::to_string(pos_) + " of " + std::to_string(size_));
    }
  }
  void skip(std::size_t n, const char* what) {
    need(n, what);
    pos_ += n;
  }
  template <typename T>
  T get(const char* what) {
    need(sizeof(T), what);
    std::uint8_t b[sizeof(T)];
    for (std::size_t i = 0; i < sizeof(T); ++i) {
      b[i] = data_[pos_ + (big_ ? sizeof(T) - 1 - i : i)];
    }
    pos_ += sizeof(T);
    T v;
    std::memcpy(&v, b, sizeof(T));
    return v;
  }
  // A count that must be non-negative and, with at least `min_bytes_each`
  // bytes per element, fit in what is left (so a garbage count cannot make a
  // parser allocate or loop for long).
  int count(const char* what, std::size_t min_bytes_each) {
    const std::int32_t n = get<std::int32_t>(what);
    if (n < 0 ||
        (min_bytes_each > 0 && static_cast<std::size_t>(n) > remaining() / min_bytes_each)) {
      throw ParseError(std::string("bad ") + what + " " + std::to_string(n) + " at offset " +
                       std::to_string(pos_ - 4) + " (" + std::to_string(remaining()) +
                       " bytes left)");
    }
    return n;
  }
  // A NUL-terminated string of at most max_len bytes (with the NUL).
  std::string cstring(const char* what, std::size_t max_len) {
    const std::size_t limit = std::min(max_len, remaining());
    for (std::size_t i = 0; i < limit; ++i) {
      if (data_[pos_ + i] == 0) {
        std::string s(reinterpret_cast<const char*>(data_ + pos_), i);
        pos_ += i + 1;
        return s;
      }
    }
    throw ParseError(std::string("unterminated ") + what + " at offset " + std::to_string(pos_));
  }
  // A fixed-size field holding a NUL-terminated string.
  std::string fixedString(std::size_t n, const char* what) {
    need(n, what);
    const char* p = reinterpret_cast<const char*>(data_ + pos_);
    pos_ += n;
    return std::string(p, strnlen(p, n));
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  bool big_;
};

class ByteWriter {
 public:
  explicit ByteWriter(bool big_endian = false) : big_(big_endian) {}
  template <typename T>
  void put(T v) {
    std::uint8_t b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    for (std::size_t i = 0; i < sizeof(T); ++i) {
      out_.push_back(b[big_ ? sizeof(T) - 1 - i : i]);
    }
  }
  void cstring(const std::string& s) {
    out_.insert(out_.end(), s.begin(), s.end());
    out_.push_back(0);
  }
  void fixedString(const std::string& s, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) out_.push_back(i < s.size() ? s[i] : 0);
  }
  void bytes(const std::vector<std::uint8_t>& b) { out_.insert(out_.end(), b.begin(), b.end()); }
  std::size_t size() const { return out_.size(); }
  // Overwrites a 4-byte little/big-endian value written earlier (for sizes).
  void patch32(std::size_t at, std::uint32_t v) {
    for (std::size_t i = 0; i < 4; ++i) {
      out_[at + (big_ ? 3 - i : i)] = static_cast<std::uint8_t>(v >> (8 * i));
    }
  }
  std::vector<std::uint8_t>& data() { return out_; }

 private:
  std::vector<std::uint8_t> out_;
  bool big_;
};

}  // namespace mocap
}  // namespace prismbot
