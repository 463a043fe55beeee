#include "experiments/study_runner.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <thread>

#include "core/config_error.hpp"
#include "experiments/atomic_file.hpp"
#include "experiments/mpi_study.hpp"
#include "experiments/mpi_world.hpp"
#include "experiments/study_fingerprint.hpp"
#include "experiments/study_process.hpp"
#include "experiments/study_report.hpp"
#include "experiments/study_signal_record.hpp"
#include "experiments/study_training.hpp"

namespace sd {
namespace fs = std::filesystem;
using json = nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

json ReadJson(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return json();
  return json::parse(in, nullptr, false);  // discarded (is_discarded) when not JSON
}

std::string Now() {
  char b[32];
  const std::time_t t = std::time(nullptr);
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return b;
}

std::string Emit(const YAML::Node& node) {
  YAML::Emitter e;
  e << node;
  return std::string(e.c_str()) + "\n";
}

// Holds an exclusive lock on OUT/study.lock, or ConfigError when another study holds it.
class FolderLock {
 public:
  explicit FolderLock(const fs::path& out) {
    const std::string file = (out / "study.lock").string();
    fd_ = open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw ConfigError(out.string(), "--out", "cannot create study.lock", "check the folder is writable");
    if (flock(fd_, LOCK_EX | LOCK_NB) != 0)
      throw ConfigError(out.string(), "--out", "another `sumodrive study` is running in this folder",
                        "wait for it, or choose another --out");
  }
  ~FolderLock() { close(fd_); }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

// A running step: a training (step 0, `cell` is the training's index) or a cell's batch (step 1).
struct Running {
  std::size_t cell;
  int step;  // 0 train, 1 batch
  Clock::time_point started;
};

class StudyRunner {
 public:
  StudyRunner(StudyConfig study, std::vector<PreparedCell> cells, StudyOptions opt)
      : s_(std::move(study)),
        cells_(std::move(cells)),
        opt_(std::move(opt)),
        states_(cells_.size()),
        plan_(PlanTrainings(s_, cells_)),
        tdone_(plan_.trainings.size()) {}
  ~StudyRunner() {
    for (const auto& [t, fd] : train_locks_) close(fd);
  }
  int Run();

 private:
  fs::path CellDir(std::size_t i) const { return fs::path(opt_.out_dir) / "cells" / cells_[i].cell.name; }
  void CheckOnly() const;
  void OpenFolder();
  std::deque<std::size_t> CellsToRun();
  std::size_t TrainingsToRun(const std::deque<std::size_t>& queue);
  bool LoadFinished(std::size_t i);
  bool LaunchReady();
  bool TrainingDone(int t);
  bool StartTraining(int t);
  void StartCell(std::size_t i);
  void OnExit(pid_t pid, int code);
  void FinishTraining(const Running& r, int code);
  void FailWaitingCells(int t, int code);
  void FinishCell(const Running& r, int code);
  void Forward(int sig);
  void OnRankEvent(const RankEvent& e);
  void RecordLostElsewhere();
  bool WaitingForRanks() const;
  int NextSignal(double timeout_s);
  void Report();
  void Progress(std::size_t i);
  int ExitStatus() const;

  StudyConfig s_;
  std::vector<PreparedCell> cells_;
  StudyOptions opt_;
  StudyRanks ranks_{MpiWorld::Get()};  // the cells shared over MPI ranks (experiments/mpi_study.hpp)
  std::vector<CellState> states_;
  StudyTrainingPlan plan_;          // the shared trainings (experiments/study_training.hpp)
  std::vector<json> tdone_;         // per training: its done.json once finished (null before)
  std::map<int, int> train_locks_;  // training -> fd of its OUT/trainings/<name>.lock (held while it runs)
  std::deque<std::size_t> queue_;   // this rank's cells still to start
  std::size_t jobs_ = 1;
  std::string fingerprint_;
  json run_;
  std::unique_ptr<StudySignals> signals_;
  std::unique_ptr<StudySignalRecord> record_;  // rank 0 of an MPI job: study.json at a signal, at once
  std::map<pid_t, Running> running_;
  int signal_ = 0;
  bool launch_ = true;  // false once a signal came
  std::size_t to_run_ = 0, finished_now_ = 0;
  Clock::time_point t0_ = Clock::now();
  Clock::time_point stopped_at_;  // when the signal came
  double wall_before_ = 0;        // s, of earlier invocations
};

void StudyRunner::CheckOnly() const {
  if (opt_.only.empty()) return;
  for (const PreparedCell& c : cells_)
    if (c.cell.name == opt_.only) return;
  throw ConfigError("", "--only", "the study has no cell named '" + opt_.only + "'",
                    "cell names are the folders of OUT/cells/, e.g. " + cells_.front().cell.name);
}

void StudyRunner::OpenFolder() {
  const fs::path out(opt_.out_dir);
  const fs::path file = out / "study.json";
  run_ = {{"started", Now()}, {"wall_seconds", 0.0}};
  if (fs::exists(file)) {
    if (!opt_.resume && opt_.only.empty())
      throw ConfigError(out.string(), "--out", "already holds a study (study.json)",
                        "pass --resume to finish it, or choose another --out");
    const json old = ReadJson(file);
    if (old.is_discarded() || !old.is_object())
      throw ConfigError(file.string(), "", "cannot be read back", "remove the folder or choose another --out");
    if (old.value("fingerprint", "") != fingerprint_)
      throw ConfigError(file.string(), "fingerprint",
                        "the folder was made from another study (hash " + old.value("fingerprint", "") +
                            " in the folder, " + fingerprint_ +
                            " now: axes, agents, seeds, configs or checkpoints differ)",
                        "resume with the study file it was made from, or choose another --out");
    if (old.contains("run") && old["run"].is_object()) {
      run_["started"] = old["run"].value("started", Now());
      wall_before_ = old["run"].value("wall_seconds", 0.0);
    }
  }
  fs::create_directories(out / "cells");
}

bool StudyRunner::LoadFinished(std::size_t i) {
  const json exit = ReadJson(CellDir(i) / "exit.json");
  if (!exit.is_object()) return false;
  const int code = exit.value("exit", -1);
  const json summary = ReadJson(CellDir(i) / "batch" / "summary.json");
  CellState& st = states_[i];
  st.exit = code;
  st.wall_seconds = exit.value("wall_seconds", 0.0);
  if (plan_.of_cell[i] >= 0 && !TrainingDone(plan_.of_cell[i])) {  // its training is gone or redone: score again
    st.status = CellStatus::kFailed;
    return false;
  }
  if ((code == 0 || code == 1) && SummaryComplete(summary)) {
    st.status = CellStatus::kDone;
    ReadCellMetrics(summary, st);
    return true;
  }
  st.status = CellStatus::kFailed;
  return false;
}

std::deque<std::size_t> StudyRunner::CellsToRun() {
  std::deque<std::size_t> queue;
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    const bool finished = LoadFinished(i);
    if (opt_.only.empty() ? !finished : cells_[i].cell.name == opt_.only) queue.push_back(i);
  }
  return queue;
}

std::size_t StudyRunner::TrainingsToRun(const std::deque<std::size_t>& queue) {
  std::set<int> needed;
  for (std::size_t i : queue)
    if (plan_.of_cell[i] >= 0 && !TrainingDone(plan_.of_cell[i])) needed.insert(plan_.of_cell[i]);
  return needed.size();
}

// Whether training `t` has finished (its done.json, read again while another rank may run it).
bool StudyRunner::TrainingDone(int t) {
  if (!tdone_[t].is_object() && !train_locks_.count(t)) tdone_[t] = ReadTrainingDone(opt_.out_dir, plan_.trainings[t]);
  return tdone_[t].is_object();
}

// Starts, in queue order while slots are free, what can run: the batch of a cell whose
// training is done (or that trains nothing), else the cell's training when no one runs it (the
// cell waits for it; a training is run by one job, and by one rank: OUT/trainings/<name>.lock).
bool StudyRunner::LaunchReady() {
  bool started = false;
  for (auto it = queue_.begin(); launch_ && running_.size() < jobs_ && it != queue_.end();) {
    const int t = plan_.of_cell[*it];
    if (t >= 0 && !TrainingDone(t)) {
      if (!train_locks_.count(t) && StartTraining(t)) started = true;
      ++it;
      continue;
    }
    StartCell(*it);
    it = queue_.erase(it);
    started = true;
  }
  return started;
}

// A killed training is redone from scratch (its folder is removed first).
bool StudyRunner::StartTraining(int t) {
  const StudyTraining& tr = plan_.trainings[t];
  const fs::path dir = TrainingDir(opt_.out_dir, tr);
  fs::create_directories(dir.parent_path());
  const int fd = open((dir.string() + ".lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw ConfigError(dir.string() + ".lock", "--out", "cannot create the training's lock file");
  if (flock(fd, LOCK_EX | LOCK_NB) != 0 || ReadTrainingDone(opt_.out_dir, tr).is_object()) {
    close(fd);  // another rank trains it, or just finished it
    return false;
  }
  train_locks_[t] = fd;
  fs::remove_all(dir);
  fs::create_directories(dir);
  WriteFileAtomic((dir / "train_config.yaml").string(), Emit(tr.config));
  const std::vector<std::string> argv = {
      "/proc/self/exe",         "train",  "--config", (dir / "train_config.yaml").string(), "--out",
      (dir / "train").string(), "--quiet"};
  running_[SpawnLogged(argv, (dir / "train.log").string(), signals_->old_mask())] = {static_cast<std::size_t>(t), 0,
                                                                                     Clock::now()};
  if (ranks_.root())
    std::fprintf(stderr, "study: training %s (scored by %zu cell(s))\n", tr.name.c_str(), tr.cells.size());
  return true;
}

void StudyRunner::StartCell(std::size_t i) {
  const fs::path dir = CellDir(i);
  fs::remove_all(dir);  // an unfinished cell reruns from scratch
  fs::create_directories(dir);
  WriteFileAtomic((dir / "config.yaml").string(), Emit(cells_[i].config));
  states_[i] = CellState{};
  states_[i].status = CellStatus::kRunning;
  std::string agent = s_.agents[cells_[i].cell.agent].spec;
  if (const int t = plan_.of_cell[i]; t >= 0)
    agent =
        "ppo:" + (TrainingDir(opt_.out_dir, plan_.trainings[t]) / tdone_[t]["checkpoint"].get<std::string>()).string();
  const std::vector<std::string> argv = {
      "/proc/self/exe", "batch", "--config", (dir / "config.yaml").string(), "--out", (dir / "batch").string(),
      "--agent",        agent,   "--quiet"};
  running_[SpawnLogged(argv, (dir / "batch.log").string(), signals_->old_mask())] = {i, 1, Clock::now()};
  ranks_.Started(i);
}

// A training ended: done.json when it exited 0 (not stopped by a signal); else its waiting
// cells fail with its exit status (--resume trains it again from scratch).
void StudyRunner::FinishTraining(const Running& r, int code) {
  const int t = static_cast<int>(r.cell);
  const StudyTraining& tr = plan_.trainings[t];
  const double wall = std::chrono::duration<double>(Clock::now() - r.started).count();
  const bool ok = code == 0 && !signal_;
  if (ok) tdone_[t] = WriteTrainingDone(opt_.out_dir, tr, wall);
  close(train_locks_[t]);
  train_locks_.erase(t);
  if (!ok && !signal_) FailWaitingCells(t, code);
  ++finished_now_;
  if (ranks_.root()) {
    const double elapsed = std::chrono::duration<double>(Clock::now() - t0_).count();
    std::fprintf(stderr, "study: [%zu/%zu] %s training %s (exit %d, %.1f s); elapsed %.0f s, ETA %.0f s\n",
                 finished_now_, to_run_,
                 ok        ? "done"
                 : signal_ ? "interrupted"
                           : "failed",
                 tr.name.c_str(), code, wall, elapsed,
                 elapsed / static_cast<double>(finished_now_) * static_cast<double>(to_run_ - finished_now_));
  }
  Report();
}

void StudyRunner::FailWaitingCells(int t, int code) {
  for (auto it = queue_.begin(); it != queue_.end();) {
    if (plan_.of_cell[*it] != t) {
      ++it;
      continue;
    }
    fs::create_directories(CellDir(*it));
    WriteFileAtomic((CellDir(*it) / "exit.json").string(),
                    json{{"exit", code}, {"step", "train"}, {"wall_seconds", 0.0}}.dump() + "\n");
    LoadFinished(*it);
    ranks_.Started(*it);
    ranks_.Finished(*it, false);
    ++finished_now_;
    Progress(*it);
    it = queue_.erase(it);
  }
}

void StudyRunner::FinishCell(const Running& r, int code) {
  CellState& st = states_[r.cell];
  st.wall_seconds = std::chrono::duration<double>(Clock::now() - r.started).count();
  WriteFileAtomic(
      (CellDir(r.cell) / "exit.json").string(),
      json{{"exit", code}, {"step", r.step == 0 ? "train" : "batch"}, {"wall_seconds", st.wall_seconds}}.dump() + "\n");
  if (!LoadFinished(r.cell) && signal_) st.status = CellStatus::kInterrupted;
  ranks_.Finished(r.cell, st.status == CellStatus::kInterrupted);
  ++finished_now_;
  Progress(r.cell);
  Report();
}

void StudyRunner::OnExit(pid_t pid, int code) {
  const auto it = running_.find(pid);
  if (it == running_.end()) return;
  const Running r = it->second;
  running_.erase(it);
  if (r.step == 0) return FinishTraining(r, code);
  FinishCell(r, code);
}

void StudyRunner::Forward(int sig) {
  std::fprintf(stderr, "study: %s: stopping the %zu running cell(s)\n", sig == SIGINT ? "SIGINT" : "SIGTERM",
               running_.size());
  for (const auto& [pid, r] : running_) kill(-pid, sig);
}

// Rank 0: what a rank > 0 reported about its cells (their files are in the shared OUT).
void StudyRunner::OnRankEvent(const RankEvent& e) {
  if (e.kind == RankEvent::Kind::kEnded) return;
  CellState& st = states_[e.cell];
  if (e.kind == RankEvent::Kind::kStarted) {
    st = CellState{};
    st.status = signal_ ? CellStatus::kInterrupted : CellStatus::kRunning;  // a late report: being stopped
  } else {
    if (!LoadFinished(e.cell) && e.interrupted) st.status = CellStatus::kInterrupted;
    ++finished_now_;
    Progress(e.cell);
  }
  Report();
}

// Rank 0 of an MPI job on a signal (as when a rank died): every running cell, its own (being
// stopped) and the other ranks', is recorded interrupted at once, before Open MPI's SIGKILL
// may end this rank; the reports that still come update them.
void StudyRunner::RecordLostElsewhere() {
  if (!ranks_.distributed() || !ranks_.root()) return;
  for (const auto& [pid, r] : running_)
    if (r.step == 1) states_[r.cell].status = CellStatus::kInterrupted;
  for (std::size_t i : ranks_.running_elsewhere()) states_[i].status = CellStatus::kInterrupted;
  Report();  // the record's note has named them
}

// Rank 0: whether to keep waiting for the reports of ranks > 0; after a signal at most
// kRankGrace (a rank that died never reports; Open MPI is ending the job anyway).
bool StudyRunner::WaitingForRanks() const {
  constexpr std::chrono::seconds kRankGrace{3};
  return ranks_.others_working() && (!signal_ || Clock::now() - stopped_at_ < kRankGrace);
}

// The next SIGINT/SIGTERM (0 none within `timeout_s`), from the wait or from the record's
// thread; study.json is written with every running cell interrupted before anything else.
int StudyRunner::NextSignal(double timeout_s) {
  int sig = signals_->Wait(timeout_s);
  if (!record_) return sig;
  if (sig)
    record_->WriteNow();
  else
    sig = record_->take();  // the thread has written it
  return sig;
}

// study.json with every running cell interrupted: what is left of them once a signal came.
json RunningInterrupted(json study) {
  for (json& c : study["cells"])
    if (c["status"] == CellStatusName(CellStatus::kRunning)) c["status"] = CellStatusName(CellStatus::kInterrupted);
  return study;
}

void StudyRunner::Report() {
  if (!ranks_.root()) return;  // rank 0 alone writes study.json / study.md
  run_["wall_seconds"] = wall_before_ + std::chrono::duration<double>(Clock::now() - t0_).count();
  for (std::size_t i = 0; i < cells_.size(); ++i)
    if (const int t = plan_.of_cell[i]; t >= 0) {
      TrainingDone(t);  // trainings of other ranks finish too
      states_[i].training = TrainingRecord(plan_.trainings[t], tdone_[t]);
    }
  json study = StudyJson(s_, cells_, states_, fingerprint_, run_);
  if (!record_) return WriteStudyReport(opt_.out_dir, study);
  json lost = RunningInterrupted(study);
  std::string names;
  for (std::size_t i : ranks_.running_elsewhere()) names += " " + cells_[i].cell.name;
  record_->Prepare(lost.dump(2) + "\n", "study: recorded interrupted, running on other ranks:" +
                                            (names.empty() ? std::string(" none") : names) +
                                            " (--resume reruns them)\n");
  const bool stopping = signal_ || record_->caught();
  WriteStudyReport(opt_.out_dir, stopping ? lost : study);
  if (!stopping && record_->caught()) record_->WriteNow();  // the signal came while this was written
}

void StudyRunner::Progress(std::size_t i) {
  if (!ranks_.root()) return;
  const CellState& st = states_[i];
  const double elapsed = std::chrono::duration<double>(Clock::now() - t0_).count();
  const double eta = elapsed / static_cast<double>(finished_now_) * static_cast<double>(to_run_ - finished_now_);
  std::string ds = st.metrics.is_object() && st.metrics.contains("driving_score")
                       ? ", DS " + std::to_string(st.metrics["driving_score"].get<double>()).substr(0, 5)
                       : "";
  std::fprintf(stderr, "study: [%zu/%zu] %s %s (exit %d%s, %.1f s); elapsed %.0f s, ETA %.0f s\n", finished_now_,
               to_run_, CellStatusName(st.status), cells_[i].cell.name.c_str(), st.exit, ds.c_str(), st.wall_seconds,
               elapsed, eta);
}

int StudyRunner::ExitStatus() const {
  if (signal_) return 128 + signal_;
  if (ranks_.remote_signal()) return 128 + ranks_.remote_signal();
  int status = 0;
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    if (!opt_.only.empty() && cells_[i].cell.name != opt_.only) continue;
    if (states_[i].status != CellStatus::kDone) return 3;
    if (states_[i].exit == 1) status = 1;
  }
  return status;
}

int StudyRunner::Run() {
  fingerprint_ = StudyFingerprint(s_, cells_);
  CheckOnly();
  std::optional<FolderLock> lock;  // in an MPI job rank 0 alone owns the folder
  std::deque<std::size_t> queue;
  if (ranks_.root()) {
    OpenFolder();
    lock.emplace(opt_.out_dir);
    queue = CellsToRun();
  }
  const std::size_t trainings = TrainingsToRun(queue);
  to_run_ = queue.size() + trainings;
  queue_ = ranks_.Deal(queue, opt_.out_dir);  // this rank's share of them
  jobs_ = opt_.jobs > 0 ? static_cast<std::size_t>(opt_.jobs)
                        : std::max<std::size_t>(1, std::thread::hardware_concurrency());
  if (ranks_.root())
    std::fprintf(stderr, "study %s: %zu cells, %zu to run%s, %zu at a time -> %s\n", s_.name.c_str(), cells_.size(),
                 queue.size(),
                 plan_.trainings.empty() ? ""
                                         : (" (" + std::to_string(trainings) + " of " +
                                            std::to_string(plan_.trainings.size()) + " trainings to run)")
                                               .c_str(),
                 jobs_, opt_.out_dir.c_str());
  signals_ = std::make_unique<StudySignals>();
  if (ranks_.distributed() && ranks_.root())
    record_ = std::make_unique<StudySignalRecord>((fs::path(opt_.out_dir) / "study.json").string());
  Report();
  while (!queue_.empty() || !running_.empty() || WaitingForRanks()) {
    if (LaunchReady()) Report();  // study.json names the running cells
    if (const int sig = NextSignal(ranks_.distributed() ? 0.2 : 1.0); sig && !signal_) {
      signal_ = sig;
      stopped_at_ = Clock::now();
      launch_ = false;
      queue_.clear();
      Forward(sig);
      RecordLostElsewhere();
    }
    int status = 0;
    for (pid_t pid; (pid = waitpid(-1, &status, WNOHANG)) > 0;) OnExit(pid, ExitCode(status));
    for (const RankEvent& e : ranks_.Poll()) OnRankEvent(e);
  }
  ranks_.Ended(signal_);
  Report();
  record_.reset();
  signals_.reset();
  return ranks_.Status(ExitStatus());
}

}  // namespace

int RunStudy(const StudyOptions& options) {
  if (options.jobs < 0) throw ConfigError("", "--jobs", "expected a number of processes >= 1 (0 = one per core)");
  StudyConfig study = LoadStudyConfig(options.study_file);
  std::vector<PreparedCell> cells = PrepareStudyCells(study);
  StudyRunner runner(std::move(study), std::move(cells), options);
  return runner.Run();
}

}  // namespace sd
