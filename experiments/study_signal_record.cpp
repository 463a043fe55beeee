#include "experiments/study_signal_record.hpp"

#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <ctime>
#include <utility>

namespace sd {

StudySignalRecord::StudySignalRecord(std::string file) : file_(std::move(file)), thread_([this] { Watch(); }) {}

StudySignalRecord::~StudySignalRecord() {
  stop_ = true;
  thread_.join();
  if (const int sig = take()) kill(getpid(), sig);  // blocked here: pending again for the caller
}

void StudySignalRecord::Prepare(std::string text, std::string note) {
  const std::lock_guard<std::mutex> lock(text_mutex_);
  text_ = std::move(text);
  note_ = std::move(note);
}

void StudySignalRecord::WriteNow() {
  std::string text, note;
  {
    const std::lock_guard<std::mutex> lock(text_mutex_);
    text = text_;
    note = note_;
  }
  if (text.empty()) return;
  const std::lock_guard<std::mutex> lock(write_mutex_);
  const std::string tmp = file_ + ".signal.tmp." + std::to_string(getpid());
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) return;  // the report's own writes say what is wrong with the folder
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (std::fclose(f) != 0 || !ok || std::rename(tmp.c_str(), file_.c_str()) != 0) {
    std::remove(tmp.c_str());
    return;
  }
  if (noted_ || note.empty()) return;
  noted_ = true;
  std::fputs(note.c_str(), stderr);
  std::fflush(stderr);
}

void StudySignalRecord::Watch() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  const timespec tick{0, 100'000'000};  // 0.1 s: how soon the destructor ends the thread
  while (!stop_) {
    const int sig = sigtimedwait(&set, nullptr, &tick);
    if (sig != SIGINT && sig != SIGTERM) continue;
    caught_ = true;
    WriteNow();
    pending_ = sig;
  }
}

}  // namespace sd
