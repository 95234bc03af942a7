#pragma once
// Read-only jobs on one background thread, one after another: the idle-time project
// checkpoint, statistics and the status-bar quality scan. They only *read* the document
// (so the GUI thread may keep reading it: hover, paint, inspector), and the Session
// defers every change of the document until the reader is idle again, so that a
// keystroke never waits on one of them (it runs right after, the window stays live).
//
// A job returns what to do with its result on the GUI thread (its continuation), which
// runs from the event loop, or from wait().

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include <QObject>

namespace hexforge::gui {

class BackgroundReader : public QObject {
  Q_OBJECT

 public:
  using Continuation = std::function<void()>;
  using Job = std::function<Continuation()>;

  explicit BackgroundReader(QObject* parent = nullptr);
  ~BackgroundReader() override;  // finishes the running job; queued ones are dropped

  // GUI thread only.
  void post(Job job);
  // Nothing queued, running or waiting for its continuation.
  bool idle() const { return outstanding_ == 0; }
  // Blocks until every posted job ran, then runs their continuations (before a
  // document is replaced or closed: the jobs read it). becameIdle() follows from the
  // event loop, not from inside this call.
  void wait();
  // Jobs started since construction (tests: shows a job really ran on this thread).
  std::size_t jobsRun() const;

 signals:
  void becameIdle();

 private:
  void loop();
  void drain();  // GUI thread: runs the finished jobs' continuations

  mutable std::mutex mutex_;
  std::condition_variable wake_, finished_;
  std::deque<Job> queue_;
  std::vector<Continuation> done_;
  std::size_t posted_ = 0, completed_ = 0, started_ = 0;  // under mutex_
  std::size_t outstanding_ = 0;                           // GUI thread: posted, continuation not yet run
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace hexforge::gui
