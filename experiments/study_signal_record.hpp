// StudySignalRecord: the study.json that rank 0 of an MPI study leaves when the job is ended
// under it. When a rank dies, Open MPI sends SIGTERM to the others and SIGKILL 1 s later
// (docs/cluster.md); between two of its waits for signals rank 0 may be busy longer than that
// (a cell's exit.json, then study.json and study.md, each written with fsync, on a loaded
// disk), and was then killed with a cell of another rank still `running` in study.json. A
// thread waits for SIGINT/SIGTERM all the time and writes, at once, the text prepared with the
// last report (every running cell `interrupted`) and says so on stderr: a plain write and rename without fsync,
// enough for a process killed on a machine that keeps running.
#pragma once

#include <atomic>
#include <mutex>
#include <string>
#include <thread>

namespace sd {

class StudySignalRecord {
 public:
  // Starts the thread. SIGINT and SIGTERM must be blocked in every thread (StudySignals) for
  // the thread to see them.
  explicit StudySignalRecord(std::string file);
  // Stops the thread; a signal it caught that no one took (take()) is raised again, so it
  // stays pending for the caller as it would without the thread.
  ~StudySignalRecord();
  StudySignalRecord(const StudySignalRecord&) = delete;
  StudySignalRecord& operator=(const StudySignalRecord&) = delete;

  // The text to write to the file if a signal comes now ("" = nothing), and the line to print
  // on stderr with it (the first time only).
  void Prepare(std::string text, std::string note = "");
  // Writes the prepared text to the file now (as the thread does on a signal).
  void WriteNow();
  // SIGINT or SIGTERM when the thread caught one since the last take(), else 0.
  int take() { return pending_.exchange(0); }
  // Whether the thread has caught a signal at all.
  bool caught() const { return caught_; }

 private:
  void Watch();

  std::string file_;
  std::mutex text_mutex_, write_mutex_;
  std::string text_, note_;
  bool noted_ = false;  // under write_mutex_
  std::atomic<int> pending_{0};
  std::atomic<bool> caught_{false}, stop_{false};
  std::thread thread_;
};

}  // namespace sd
