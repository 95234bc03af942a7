#include "hexforge/kernel/blob.hpp"

namespace hexforge::kernel {

std::string toHex(const BlobDigest& digest) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out;
  out.reserve(64);
  for (std::uint8_t b : digest) {
    out.push_back(kDigits[b >> 4]);
    out.push_back(kDigits[b & 15]);
  }
  return out;
}

bool parseDigest(std::string_view text, BlobDigest& out) {
  if (text.size() != 64) return false;
  auto nibble = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    return -1;  // one spelling per digest: lower case only
  };
  BlobDigest d{};
  for (std::size_t i = 0; i < 32; ++i) {
    const int hi = nibble(text[2 * i]), lo = nibble(text[2 * i + 1]);
    if (hi < 0 || lo < 0) return false;
    d[i] = std::uint8_t(hi * 16 + lo);
  }
  out = d;
  return true;
}

}  // namespace hexforge::kernel
