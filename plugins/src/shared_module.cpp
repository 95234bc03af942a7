#include "shared_module.hpp"

#include <dlfcn.h>

namespace hexforge::plugins {

namespace {

std::string lastError(const char* fallback) {
  const char* e = dlerror();
  return e ? e : fallback;
}

}  // namespace

SharedModule SharedModule::open(const std::filesystem::path& file, std::string& error) {
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) error = lastError("dlopen failed without a message");
  return SharedModule(handle);
}

SharedModule& SharedModule::operator=(SharedModule&& other) noexcept {
  if (this != &other) {
    if (handle_) dlclose(handle_);
    handle_ = other.handle_;
    other.handle_ = nullptr;
  }
  return *this;
}

SharedModule::~SharedModule() {
  if (handle_) dlclose(handle_);
}

void* SharedModule::symbol(const char* name, std::string& error) const {
  dlerror();  // a null symbol is only an error if dlerror says so
  void* p = dlsym(handle_, name);
  if (!p) error = lastError("the symbol is null");
  return p;
}

void* SharedModule::release() {
  void* h = handle_;
  handle_ = nullptr;
  return h;
}

}  // namespace hexforge::plugins
