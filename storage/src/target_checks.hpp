#pragma once
// Private to storage/: the strict checks run on a target file before OpenMesh reads it.
// OpenMesh's readers accept almost anything (measured on 9.0: a NaN vertex line is dropped
// and shifts every later index, a truncated OFF repeats its last face, a huge declared
// count allocates and then reads garbage, plain text reads as an empty mesh), so each
// format's structure, counts, numbers and indices are checked here first, with the line or
// byte of the first problem. OpenMesh then only ever sees well-formed input, and the
// reader cross-checks what it delivered against these counts.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "hexforge/storage/file_error.hpp"

namespace hexforge::storage::detail {

struct CheckedCounts {
  std::size_t points = 0;  // vertices OpenMesh must deliver
  std::size_t faces = 0;   // faces in the file
  // Faces OpenMesh drops on its own (OBJ: all corners collapse; STL: two coincident
  // corners), counted so the report can say so and the cross-check can allow for them.
  std::size_t facesOpenMeshDrops = 0;
  bool binary = false;  // PLY: the body is binary
  // OBJ: where each "mtllib" statement starts. OpenMesh's OBJ reader opens the material
  // file it names (relative to the working directory when reading from memory), so the
  // reader hides these lines from it: an untrusted file must not make Hexforge read others.
  std::vector<std::size_t> materialLibraryOffsets;
};

CheckedCounts checkObj(std::string_view text, const std::string& source);
CheckedCounts checkOff(std::string_view text, const std::string& source);
CheckedCounts checkAsciiStl(std::string_view text, const std::string& source);
CheckedCounts checkPly(std::string_view bytes, const std::string& source);

// Splits text into lines with 1-based numbers and refuses control bytes (binary data
// handed to a text reader) with their line.
class TextLines {
 public:
  TextLines(std::string_view text, const std::string& source) : text_(text), source_(source) {}
  // The next line with its blanks trimmed; false at the end of the text.
  bool next(std::string_view& line);
  std::size_t line() const { return line_; }  // of the last line next() returned
  std::size_t rest() const { return text_.size() - pos_; }  // bytes not read yet
  [[noreturn]] void fail(std::string problem) const { throw FileError(source_, line_, std::move(problem)); }

 private:
  std::string_view text_;
  const std::string& source_;
  std::size_t pos_ = 0;
  std::size_t line_ = 0;
};

// Blank-separated words of a line.
std::vector<std::string_view> words(std::string_view line);
// A finite number, the whole word (a leading '+' allowed); fails the line otherwise.
double finiteNumber(const TextLines& lines, std::string_view word, const char* what);
// The same, also within the normal range of a float (or zero): OpenMesh 9 reads every
// coordinate of the text formats as a float.
double floatNumber(const TextLines& lines, std::string_view word, const char* what);
// A whole-word integer; fails the line otherwise.
std::int64_t wholeInteger(const TextLines& lines, std::string_view word, const char* what);
// A word quoted for a message, cut when long and with unprintable bytes as \xNN.
std::string quotedWord(std::string_view word);

}  // namespace hexforge::storage::detail
