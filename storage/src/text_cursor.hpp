#pragma once
// Private to storage/: what the text mesh readers (legacy VTK, VTU's ASCII arrays,
// OpenVolumeMesh) share — a whitespace-token cursor over untrusted text that counts lines
// as it goes, and number parsing without locales or allocation (whole files: whole_file.hpp).

#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "hexforge/storage/file_error.hpp"

namespace hexforge::storage::detail {

// A token for an error message: printable, \xNN for other bytes, cut after 40 characters.
std::string quotedToken(std::string_view token);

class TextCursor {
 public:
  TextCursor(std::string_view text, const std::string& source, std::size_t firstLine = 1)
      : p_(text.data()), begin_(text.data()), end_(text.data() + text.size()), source_(source), line_(firstLine) {}

  [[noreturn]] void fail(std::string problem) const { throw FileError(source_, line_, std::move(problem)); }
  [[noreturn]] void failAt(std::size_t line, std::string problem) const {
    throw FileError(source_, line, std::move(problem));
  }

  // Skips blanks and newlines (and, when `comments`, '#' to the end of the line); false at the end.
  bool skipBlanks() {
    while (p_ != end_) {
      const char c = *p_;
      if (c == '\n') {
        ++line_;
      } else if (c == '#' && comments_) {
        while (p_ != end_ && *p_ != '\n') ++p_;
        continue;
      } else if (c != ' ' && c != '\t' && c != '\r' && c != '\v' && c != '\f') {
        return true;
      }
      ++p_;
    }
    return false;
  }
  void allowComments(bool on) { comments_ = on; }

  bool atEnd() { return !skipBlanks(); }
  std::string_view peek() {
    if (!skipBlanks()) return {};
    const char* q = p_;
    while (q != end_ && !isBlank(*q)) ++q;
    return {p_, static_cast<std::size_t>(q - p_)};
  }
  // The next token; `what` words the error when the text ends first.
  std::string_view token(const std::string& what) {
    const std::string_view t = peek();
    if (t.empty()) fail("file ends before " + what);
    p_ += t.size();
    return t;
  }
  void expect(std::string_view word, const std::string& context) {
    const std::string_view t = token(std::string(word) + " (" + context + ")");
    if (t != word) fail("expected '" + std::string(word) + "' (" + context + "), got " + quotedToken(t));
  }
  // The rest of the current line (without the newline); moves to the next line.
  std::string_view restOfLine() {
    const char* q = p_;
    while (q != end_ && *q != '\n') ++q;
    std::string_view line(p_, static_cast<std::size_t>(q - p_));
    p_ = q;
    if (p_ != end_) {
      ++p_;
      ++line_;
    }
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.remove_suffix(1);
    return line;
  }

  std::int64_t integer(const std::string& what) {
    const std::string_view t = token(what);
    std::int64_t v = 0;
    const char* start = t.data() + (t.size() > 1 && t[0] == '+');
    const auto [q, ec] = std::from_chars(start, t.data() + t.size(), v);
    if (ec == std::errc::result_out_of_range) fail(what + " " + quotedToken(t) + " is out of the 64-bit range");
    if (ec != std::errc() || q != t.data() + t.size()) fail("expected an integer (" + what + "), got " + quotedToken(t));
    return v;
  }
  // A count: non-negative, at most `limit`, and never more than the rest of the text could
  // hold at `bytesPer` bytes per item, so a declared size allocates nothing by itself.
  std::size_t count(const std::string& what, std::uint64_t bytesPer, std::uint64_t limit = UINT32_MAX) {
    const std::int64_t n = integer(what);
    if (n < 0) fail(what + " " + std::to_string(n) + " is negative");
    if (static_cast<std::uint64_t>(n) > limit)
      fail(what + " " + std::to_string(n) + " is too large (at most " + std::to_string(limit) + ")");
    if (bytesPer && static_cast<std::uint64_t>(n) > static_cast<std::uint64_t>(end_ - p_) / bytesPer)
      fail(what + " " + std::to_string(n) + " is more than the rest of the file can hold");
    return static_cast<std::size_t>(n);
  }
  double real(const std::string& what, bool finite) {
    const std::string_view t = token(what);
    double v = 0;
    const char* start = t.data() + (t.size() > 1 && t[0] == '+');
    const auto [q, ec] = std::from_chars(start, t.data() + t.size(), v);
    if (ec == std::errc::result_out_of_range) fail(what + " " + quotedToken(t) + " is out of the range of a double");
    if (ec != std::errc() || q != t.data() + t.size()) fail("expected a number (" + what + "), got " + quotedToken(t));
    if (finite && !std::isfinite(v)) fail(what + " " + quotedToken(t) + " is not finite");
    return v;
  }

  std::size_t line() const { return line_; }
  std::size_t remaining() const { return static_cast<std::size_t>(end_ - p_); }
  std::size_t offset() const { return static_cast<std::size_t>(p_ - begin_); }

 private:
  static bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; }

  const char* p_;
  const char* begin_;
  const char* end_;
  const std::string& source_;
  std::size_t line_;
  bool comments_ = false;
};

}  // namespace hexforge::storage::detail
