#pragma once
#include <cstddef>
#include <stdexcept>
#include <string>

namespace hexforge::storage {

// An error in a user's file: what() reads "FILE:LINE: problem" (or "FILE: problem" when
// the problem has no line), ready to be printed as the CLI's one-line message.
class FileError : public std::runtime_error {
 public:
  FileError(std::string file, std::size_t line, std::string problem);
  const std::string& file() const { return file_; }
  std::size_t line() const { return line_; }  // 1-based; 0 = whole file
  const std::string& problem() const { return problem_; }

 private:
  std::string file_;
  std::size_t line_;
  std::string problem_;
};

}  // namespace hexforge::storage
