#pragma once
// Private to storage/: the output buffer shared by the mesh writers. Writers reserve room for
// a whole record, format into it with std::to_chars, and commit what they used, so a large
// export is one buffer and no per-number allocation or stream state.

#include <algorithm>
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "hexforge/kernel/huge_pages.hpp"

namespace hexforge::storage::detail {

// Longest shortest-round-trip double ("-2.2250738585072014e-308") and 64-bit integer.
inline constexpr std::size_t kMaxDoubleChars = 24;
inline constexpr std::size_t kMaxIntegerChars = 20;

// Characters of the longest of `values` in decimal.
template <class Int>
std::size_t widestInteger(const std::vector<Int>& values) {
  std::size_t widest = 1;
  char scratch[kMaxIntegerChars];
  for (Int v : values) {
    const auto n =
        static_cast<std::size_t>(std::to_chars(scratch, scratch + sizeof scratch, v).ptr - scratch);
    widest = std::max(widest, n);
  }
  return widest;
}

inline std::size_t decimalDigits(std::uint64_t v) {
  std::size_t n = 1;
  while (v >= 10) {
    v /= 10;
    ++n;
  }
  return n;
}

class TextBuffer {
 public:
  // `bound` should be an upper bound of the output: the buffer is then allocated once (in
  // huge pages) and never copied. Outgrowing it stays correct, only slower.
  explicit TextBuffer(std::size_t bound) {
    bound = std::max<std::size_t>(bound, 256);
    text_.reserve(bound);
    kernel::adviseHugePages(text_.data(), text_.capacity());
    text_.resize(bound);
  }

  // Room for at least `n` characters at the returned position; pass the end of what was
  // written to commit().
  char* reserve(std::size_t n) {
    if (text_.size() - used_ < n) text_.resize(std::max(text_.size() * 2, used_ + n));
    return text_.data() + used_;
  }
  void commit(char* end) { used_ = static_cast<std::size_t>(end - text_.data()); }

  void append(std::string_view s) {
    char* p = reserve(s.size());
    commit(std::copy(s.begin(), s.end(), p));
  }
  void appendLine(std::uint64_t n) {
    char* p = reserve(kMaxIntegerChars + 1);
    p = std::to_chars(p, p + kMaxIntegerChars, n).ptr;
    *p++ = '\n';
    commit(p);
  }

  std::string take() && {
    text_.resize(used_);
    return std::move(text_);
  }

 private:
  std::string text_;
  std::size_t used_ = 0;
};

// Shortest text that reads back as the same double (std::to_chars without a precision).
inline char* writeDouble(char* p, double v) { return std::to_chars(p, p + kMaxDoubleChars, v).ptr; }

template <class Int>
char* writeInteger(char* p, Int v) {
  return std::to_chars(p, p + kMaxIntegerChars, v).ptr;
}

}  // namespace hexforge::storage::detail
