#include "experiments/junit_report.hpp"

#include <cstdio>
#include <sstream>

#include "experiments/atomic_file.hpp"
#include "experiments/expect_check.hpp"

namespace sd {
using nlohmann::json;
namespace {

std::string Escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        // XML 1.0 allows no control characters but tab, newline and carriage return.
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\t' || c == '\n' || c == '\r') out += c;
    }
  }
  return out;
}

std::string Seconds(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", s);
  return b;
}

// The stderr lines the episode's process wrote while it ran (SUMO's warnings), one per line
// after a heading; "" when none.
std::string Messages(const json& e) {
  const json lines = e.value("messages", json::array());
  if (lines.empty()) return "";
  std::string s = "\nstderr of the episode (SUMO's warnings and errors):";
  for (const json& l : lines) s += "\n" + l.get<std::string>();
  return s;
}

// One episode's <testcase>; counts its failure or error.
std::string EpisodeCase(const std::string& suite, const json& e, const std::vector<ExpectBound>& bounds, int& failures,
                        int& errors) {
  std::ostringstream x;
  const std::string name = e.at("route").get<std::string>() + " seed " + std::to_string(e.at("seed").get<int>());
  x << "    <testcase classname=\"" << Escape(suite) << "\" name=\"" << Escape(name) << "\" time=\""
    << Seconds(e.value("wall_seconds", 0.0)) << "\">\n";
  if (e.contains("crash")) {
    ++errors;
    const std::string signal = e["crash"].value("signal", std::string("a signal"));
    const std::string reason = e["crash"].value("reason", "the episode's process died by " + signal);
    x << "      <error type=\"crashed\" message=\"" << Escape(reason) << "\"/>\n";
    std::string err;
    for (const json& l : e["crash"].value("last_stderr", json::array())) err += l.get<std::string>() + "\n";
    x << "      <system-err>" << Escape(err) << "</system-err>\n";
  } else {
    const std::vector<MissedExpectation> missed = MissedEpisodeExpectations(e, bounds);
    if (!missed.empty()) {
      ++failures;
      std::string msg;
      for (const MissedExpectation& m : missed) msg += (msg.empty() ? "" : "; ") + DescribeEpisodeMiss(m);
      x << "      <failure type=\"expect\" message=\"" << Escape(msg) << "\"/>\n";
    }
  }
  char out[256];
  std::snprintf(out, sizeof out, "DS %.3f RC %.3f IS %.3f, end %s, %.1f s simulated", e.value("driving_score", 0.0),
                e.value("route_completion", 0.0), e.value("infraction_score", 0.0),
                e.value("end", std::string("?")).c_str(), e.value("sim_seconds", 0.0));
  x << "      <system-out>" << Escape(out + Messages(e)) << "</system-out>\n    </testcase>\n";
  return x.str();
}

}  // namespace

std::string JunitXml(const json& summary, const std::vector<ExpectBound>& aggregate_bounds,
                     const std::vector<ExpectBound>& episode_bounds) {
  const std::string suite = summary.value("config", std::string("batch"));
  std::ostringstream cases;
  int failures = 0, errors = 0, tests = 0;
  double time = 0;
  for (const json& e : summary.at("episodes")) {
    cases << EpisodeCase(suite, e, episode_bounds, failures, errors);
    ++tests;
    time += e.value("wall_seconds", 0.0);
  }
  ++tests;
  cases << "    <testcase classname=\"" << Escape(suite) << "\" name=\"aggregate\" time=\"0.000\">\n";
  const std::vector<MissedExpectation> missed = MissedExpectations(summary.at("aggregate"), aggregate_bounds);
  if (!missed.empty()) {
    ++failures;
    std::string msg;
    for (const MissedExpectation& m : missed) msg += (msg.empty() ? "" : "; ") + DescribeMiss(m);
    cases << "      <failure type=\"expect\" message=\"" << Escape(msg) << "\"/>\n";
  }
  cases << "    </testcase>\n";
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites tests=\"" << tests << "\" failures=\"" << failures
    << "\" errors=\"" << errors << "\" time=\"" << Seconds(time) << "\">\n  <testsuite name=\"" << Escape(suite)
    << "\" tests=\"" << tests << "\" failures=\"" << failures << "\" errors=\"" << errors << "\" skipped=\"0\" time=\""
    << Seconds(time) << "\">\n"
    << cases.str() << "  </testsuite>\n</testsuites>\n";
  return x.str();
}

void WriteJunit(const std::string& file, const json& summary, const std::vector<ExpectBound>& aggregate_bounds,
                const std::vector<ExpectBound>& episode_bounds) {
  WriteFileAtomic(file, JunitXml(summary, aggregate_bounds, episode_bounds));
}

}  // namespace sd
