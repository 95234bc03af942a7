#include "hexforge/gui/background_reader.hpp"

#include <exception>

#include <QMetaObject>

namespace hexforge::gui {

BackgroundReader::BackgroundReader(QObject* parent) : QObject(parent), thread_([this] { loop(); }) {}

BackgroundReader::~BackgroundReader() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
    queue_.clear();
  }
  wake_.notify_all();
  thread_.join();
}

void BackgroundReader::post(Job job) {
  ++outstanding_;
  {
    std::lock_guard lock(mutex_);
    queue_.push_back(std::move(job));
    ++posted_;
  }
  wake_.notify_one();
}

void BackgroundReader::loop() {
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return stop_ || !queue_.empty(); });
    if (stop_) return;
    Job job = std::move(queue_.front());
    queue_.pop_front();
    ++started_;
    lock.unlock();
    Continuation then;
    try {
      then = job();
    } catch (const std::exception&) {
      // A job reports its own errors through its continuation; one that throws anyway
      // has nothing to show.
    }
    lock.lock();
    done_.push_back(std::move(then));
    ++completed_;
    finished_.notify_all();
    // Not through a timer: the continuation (and a deferred keystroke) runs on the
    // event loop's next pass.
    QMetaObject::invokeMethod(this, [this] { drain(); }, Qt::QueuedConnection);
  }
}

void BackgroundReader::drain() {
  std::vector<Continuation> ready;
  {
    std::lock_guard lock(mutex_);
    ready.swap(done_);
  }
  if (ready.empty()) return;
  for (auto& then : ready)
    if (then) then();
  outstanding_ -= ready.size();
  // From the event loop, never from inside wait(): the Session runs deferred changes on
  // it, which must not happen in the middle of whatever called wait().
  if (outstanding_ == 0)
    QMetaObject::invokeMethod(
        this,
        [this] {
          if (idle()) emit becameIdle();
        },
        Qt::QueuedConnection);
}

void BackgroundReader::wait() {
  {
    std::unique_lock lock(mutex_);
    finished_.wait(lock, [this] { return completed_ == posted_; });
  }
  drain();
}

std::size_t BackgroundReader::jobsRun() const {
  std::lock_guard lock(mutex_);
  return started_;
}

}  // namespace hexforge::gui
