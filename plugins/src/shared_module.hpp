#pragma once
// One dlopen handle, closed on destruction unless released. Internal to the host.

#include <filesystem>
#include <string>

namespace hexforge::plugins {

class SharedModule {
 public:
  // RTLD_NOW: an unresolved symbol fails here, with dlerror's message, rather than as a
  // crash in the middle of an operator. RTLD_LOCAL: one plugin's symbols never satisfy
  // another's, so two plugins may use the same internal names.
  static SharedModule open(const std::filesystem::path& file, std::string& error);

  SharedModule() = default;
  SharedModule(SharedModule&& other) noexcept : handle_(other.handle_) { other.handle_ = nullptr; }
  SharedModule& operator=(SharedModule&& other) noexcept;
  SharedModule(const SharedModule&) = delete;
  SharedModule& operator=(const SharedModule&) = delete;
  ~SharedModule();

  explicit operator bool() const { return handle_ != nullptr; }
  // nullptr (and `error` set) when the module does not define `name`.
  void* symbol(const char* name, std::string& error) const;
  // Gives up ownership: the module stays mapped until the process ends.
  void* release();

 private:
  explicit SharedModule(void* handle) : handle_(handle) {}
  void* handle_ = nullptr;
};

}  // namespace hexforge::plugins
