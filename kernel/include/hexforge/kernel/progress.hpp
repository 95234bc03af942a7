#pragma once
// Progress reporting and cancellation for long operators. The operator calls report()
// now and then and checkpoint() where stopping is safe; a cancelled operation throws
// Cancelled from checkpoint(), and the document rolls the whole transaction back.

#include <atomic>
#include <functional>
#include <string>
#include <string_view>

#include "hexforge/kernel/errors.hpp"

namespace hexforge::kernel {

class Cancelled : public KernelError {
 public:
  Cancelled() : KernelError("operation cancelled; nothing was changed") {}
};

class Progress {
 public:
  using Callback = std::function<void(double fraction, std::string_view message)>;
  Progress() = default;
  explicit Progress(Callback callback) : callback_(std::move(callback)) {}

  void report(double fraction, std::string_view message = {}) const {
    if (callback_) callback_(fraction, message);
  }
  // Any thread may cancel; the operator notices at its next checkpoint().
  void cancel() { cancelled_.store(true, std::memory_order_relaxed); }
  bool cancelled() const { return cancelled_.load(std::memory_order_relaxed); }
  void checkpoint() const {
    if (cancelled()) throw Cancelled();
  }

 private:
  Callback callback_;
  std::atomic<bool> cancelled_{false};
};

}  // namespace hexforge::kernel
