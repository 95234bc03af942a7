#include "hexforge/storage/file_error.hpp"

#include <utility>

namespace hexforge::storage {

namespace {

std::string describe(const std::string& file, std::size_t line, const std::string& problem) {
  std::string text = file;
  if (line != 0) {
    text += ':';
    text += std::to_string(line);
  }
  text += ": ";
  text += problem;
  return text;
}

}  // namespace

FileError::FileError(std::string file, std::size_t line, std::string problem)
    : std::runtime_error(describe(file, line, problem)),
      file_(std::move(file)),
      line_(line),
      problem_(std::move(problem)) {}

}  // namespace hexforge::storage
