#include "experiments/mpi_study.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "core/config_error.hpp"
#include "experiments/atomic_file.hpp"
#include "experiments/mpi_world.hpp"

namespace sd {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string Host() {
  char host[256] = {};
  gethostname(host, sizeof(host) - 1);
  return host;
}

// The file rank 0 leaves in OUT for the other ranks to find while they are dealt their cells.
fs::path MarkerFile(const std::string& out_dir) { return fs::path(out_dir) / ".study_ranks"; }

std::string ReadText(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// "" when this rank sees rank 0's marker in its `out_dir`; else what is wrong.
std::string SharedFolderProblem(const std::string& out_dir, const json& plan, int rank) {
  if (ReadText(MarkerFile(out_dir)) == plan["marker"].get<std::string>()) return "";
  return "rank " + std::to_string(rank) + " (host " + Host() + ") does not see rank 0's study folder " +
         plan["out"].get<std::string>() + " (host " + plan["host"].get<std::string>() + ") at --out '" + out_dir +
         "': every rank writes its cells into that one folder, so it must be on a file system all ranks share";
}

// "study: 4 cells to run over 2 ranks (rank 0: 2, rank 1: 2)".
void PrintShares(const std::vector<int>& per_rank, std::size_t total) {
  std::string shares;
  for (std::size_t r = 0; r < per_rank.size(); ++r)
    shares += (r ? ", rank " : "rank ") + std::to_string(r) + ": " + std::to_string(per_rank[r]);
  std::fprintf(stderr, "study: %zu cells to run over %zu ranks (%s)\n", total, per_rank.size(), shares.c_str());
}

}  // namespace

bool StudyRanks::root() const { return world_.root(); }
bool StudyRanks::distributed() const { return world_.distributed(); }

std::deque<std::size_t> StudyRanks::Deal(const std::deque<std::size_t>& queue, const std::string& out_dir) {
  if (!distributed()) return queue;
  json plan;
  if (root()) {
    const auto now = std::chrono::system_clock::now().time_since_epoch();
    const std::string marker = Host() + " pid " + std::to_string(getpid()) + " at " +
                               std::to_string(std::chrono::duration_cast<std::chrono::nanoseconds>(now).count());
    WriteFileAtomic(MarkerFile(out_dir).string(), marker);
    plan = {{"marker", marker},
            {"host", Host()},
            {"out", fs::absolute(out_dir).string()},
            {"queue", std::vector<std::size_t>(queue.begin(), queue.end())}};
  }
  plan = json::parse(world_.Broadcast(plan.dump()));
  const std::vector<std::string> problems =
      world_.AllGather(root() ? "" : SharedFolderProblem(out_dir, plan, world_.rank()));
  if (root()) {
    std::error_code ec;
    fs::remove(MarkerFile(out_dir), ec);
  }
  for (const std::string& p : problems)
    if (!p.empty())
      throw ConfigError("", "--out", p, "give every rank the same --out on a shared file system (docs/cluster.md)");
  const std::vector<std::size_t> all = plan["queue"].get<std::vector<std::size_t>>();
  const std::size_t n = static_cast<std::size_t>(world_.size()), me = static_cast<std::size_t>(world_.rank());
  std::deque<std::size_t> mine;
  std::vector<int> per_rank(n, 0);
  for (std::size_t j = 0; j < all.size(); ++j) {
    ++per_rank[j % n];
    if (j % n == me) mine.push_back(all[j]);
  }
  if (root()) {
    ended_.assign(n, false);
    ended_[0] = true;
    PrintShares(per_rank, all.size());
  }
  return mine;
}

void StudyRanks::SendToRoot(const std::string& message) {
  if (distributed() && !root()) world_.Send(0, message);
}

void StudyRanks::Started(std::size_t cell) { SendToRoot(json{{"kind", "started"}, {"cell", cell}}.dump()); }

void StudyRanks::Finished(std::size_t cell, bool interrupted) {
  SendToRoot(json{{"kind", "finished"}, {"cell", cell}, {"interrupted", interrupted}}.dump());
}

void StudyRanks::Ended(int signal) { SendToRoot(json{{"kind", "ended"}, {"signal", signal}}.dump()); }

std::vector<RankEvent> StudyRanks::Poll() {
  std::vector<RankEvent> events;
  if (!distributed() || !root()) return events;
  while (auto m = world_.TryReceive()) {
    const json j = json::parse(m->second);
    RankEvent e;
    e.rank = m->first;
    const std::string kind = j.at("kind");
    if (kind == "started") {
      e.kind = RankEvent::Kind::kStarted;
      elsewhere_.insert(e.cell = j.at("cell"));
    } else if (kind == "finished") {
      e.kind = RankEvent::Kind::kFinished;
      elsewhere_.erase(e.cell = j.at("cell"));
      e.interrupted = j.at("interrupted");
    } else {
      e.kind = RankEvent::Kind::kEnded;
      e.signal = j.at("signal");
      ended_.at(static_cast<std::size_t>(e.rank)) = true;
      if (e.signal && !remote_signal_) remote_signal_ = e.signal;
    }
    events.push_back(e);
  }
  return events;
}

bool StudyRanks::others_working() const {
  for (bool e : ended_)
    if (!e) return true;
  return false;
}

int StudyRanks::Status(int status) {
  if (!distributed()) return status;
  if (root() && others_working()) {  // a rank that never reported (it died): no collective
    std::fprintf(stderr, "study: a rank did not report its end; ending the job with status %d\n", status);
    std::fflush(stderr);
    world_.Abort(status);
  }
  // Point to point, polled: a rank waiting in a blocking MPI call would spin on a core that
  // rank 0's last cells need (Open MPI busy-waits).
  if (root()) {
    for (int r = 1; r < world_.size(); ++r) world_.Send(r, std::to_string(status));
    return status;
  }
  for (;;) {
    if (const auto m = world_.TryReceive()) return std::stoi(m->second);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

}  // namespace sd
