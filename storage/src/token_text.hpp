#pragma once
// Private to storage/: how a file's bytes appear in an error message — quoted, binary
// bytes as \xNN so the message stays one printable line, long tokens cut. One spelling
// for every reader.

#include <string>
#include <string_view>

namespace hexforge::storage::detail {

inline std::string escapedByte(unsigned char c) {
  static constexpr char kHexDigits[] = "0123456789abcdef";
  return {'\\', 'x', kHexDigits[c >> 4], kHexDigits[c & 15]};
}

inline std::string quotedToken(std::string_view token) {
  constexpr std::size_t kMaxShown = 40;
  std::string out = "'";
  for (std::size_t i = 0; i < token.size() && i < kMaxShown; ++i) {
    const auto c = static_cast<unsigned char>(token[i]);
    out += c >= 0x20 && c < 0x7f ? std::string(1, char(c)) : escapedByte(c);
  }
  if (token.size() > kMaxShown) out += "...";
  return out + "'";
}

}  // namespace hexforge::storage::detail
