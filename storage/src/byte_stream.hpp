#pragma once
// Little-endian byte writer and a bounds-checked reader for the project BLOBs
// (blob_codec.cpp). The reader is strict so that every accepted blob has exactly one
// encoding: varints must be minimal, counts must fit in what is left, and the caller
// checks that nothing trails. That makes decode∘encode the identity on accepted input,
// which the fuzzer checks.

#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "hexforge/storage/blob_codec.hpp"

namespace hexforge::storage::detail {

static_assert(sizeof(double) == 8, "doubles are stored as IEEE 754 binary64");

// Blobs are little-endian on every machine (std::byteswap is C++23).
inline std::uint64_t byteswap(std::uint64_t v) {
  std::uint64_t r = 0;
  for (int i = 0; i < 8; ++i) r = (r << 8) | ((v >> (8 * i)) & 0xFF);
  return r;
}

class ByteWriter {
 public:
  explicit ByteWriter(std::size_t reserve = 0) { out_.reserve(reserve); }

  void byte(std::uint8_t b) { out_.push_back(char(b)); }

  // Unsigned LEB128.
  void varint(std::uint64_t v) {
    while (v >= 0x80) {
      out_.push_back(char(std::uint8_t(v) | 0x80));
      v >>= 7;
    }
    out_.push_back(char(v));
  }

  // A signed difference, zig-zag folded so that small steps either way take one byte.
  void step(std::int64_t d) { varint((std::uint64_t(d) << 1) ^ std::uint64_t(d >> 63)); }

  void real(double x) {
    std::uint64_t bits;
    std::memcpy(&bits, &x, 8);
    if constexpr (std::endian::native != std::endian::little) bits = byteswap(bits);
    char bytes[8];
    std::memcpy(bytes, &bits, 8);
    out_.append(bytes, 8);
  }

  void bytes(std::string_view s) { out_.append(s); }

  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

class ByteReader {
 public:
  // `what` names the blob in every message ("delta blob").
  ByteReader(std::string_view data, std::string what) : data_(data), what_(std::move(what)) {}

  std::size_t remaining() const { return data_.size() - pos_; }
  std::size_t offset() const { return pos_; }

  [[noreturn]] void fail(const std::string& problem) const { throw BlobError(what_ + ": " + problem); }

  std::uint8_t byte(const char* field) {
    need(1, field);
    return std::uint8_t(data_[pos_++]);
  }

  std::uint64_t varint(const char* field) {
    // Most ids and counts are one byte.
    if (pos_ < data_.size() && !(std::uint8_t(data_[pos_]) & 0x80)) return std::uint8_t(data_[pos_++]);
    std::uint64_t v = 0;
    for (int shift = 0;; shift += 7) {
      if (pos_ >= data_.size()) fail(std::string(field) + ": varint runs past the end at byte " + std::to_string(pos_));
      const std::uint8_t b = std::uint8_t(data_[pos_++]);
      if (shift == 63 && b > 1) fail(std::string(field) + ": varint exceeds 64 bits at byte " + std::to_string(pos_ - 1));
      v |= std::uint64_t(b & 0x7F) << shift;
      if (!(b & 0x80)) {
        if (b == 0 && shift > 0) fail(std::string(field) + ": overlong varint at byte " + std::to_string(pos_ - 1));
        return v;
      }
    }
  }

  std::uint32_t u32(const char* field) {
    const std::uint64_t v = varint(field);
    if (v > 0xFFFFFFFFu) fail(std::string(field) + " " + std::to_string(v) + " exceeds 32 bits");
    return std::uint32_t(v);
  }

  // A count of items that take at least `minBytes` each: refused before anything is
  // allocated when the rest of the blob could not hold that many.
  std::size_t count(const char* field, std::size_t minBytes) {
    const std::uint64_t n = varint(field);
    if (n > remaining() / minBytes)
      fail(std::string(field) + " count " + std::to_string(n) + " exceeds remaining " + std::to_string(remaining()) +
           " bytes");
    return std::size_t(n);
  }

  // Next id of a zig-zag delta-coded sequence; `previous` is updated.
  std::uint32_t id(const char* field, std::int64_t& previous) {
    const std::uint64_t z = varint(field);
    const std::int64_t d = std::int64_t(z >> 1) ^ -std::int64_t(z & 1);
    // |d| < 2^63 and previous < 2^32: the sum cannot overflow once d is range-checked.
    if (d > std::int64_t(0xFFFFFFFFu) || d < -std::int64_t(0xFFFFFFFFu))
      fail(std::string(field) + ": id step " + std::to_string(d) + " out of range");
    const std::int64_t v = previous + d;
    if (v < 0 || v >= std::int64_t(0xFFFFFFFFu))
      fail(std::string(field) + ": id " + std::to_string(v) + " is not a 32-bit element id");
    previous = v;
    return std::uint32_t(v);
  }

  double real(const char* field) {
    need(8, field);
    std::uint64_t bits;
    std::memcpy(&bits, data_.data() + pos_, 8);
    if constexpr (std::endian::native != std::endian::little) bits = byteswap(bits);
    pos_ += 8;
    double x;
    std::memcpy(&x, &bits, 8);
    return x;
  }

  std::string_view bytes(std::size_t n, const char* field) {
    need(n, field);
    const std::string_view s = data_.substr(pos_, n);
    pos_ += n;
    return s;
  }

  void finish() const {
    if (pos_ != data_.size())
      fail(std::to_string(data_.size() - pos_) + " trailing bytes after offset " + std::to_string(pos_));
  }

 private:
  void need(std::size_t n, const char* field) const {
    if (n > remaining())
      fail(std::string(field) + ": needs " + std::to_string(n) + " bytes at offset " + std::to_string(pos_) + ", " +
           std::to_string(remaining()) + " remain");
  }

  std::string_view data_;
  std::size_t pos_ = 0;
  std::string what_;
};

}  // namespace hexforge::storage::detail
