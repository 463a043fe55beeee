// JUnit XML of a batch (`sumodrive batch --junit FILE`) for CI systems: one <testsuite> named
// after the config, one <testcase> per episode ("<route> seed <n>", its wall time in s) that
// fails when the episode misses an `expect.episode:` bound and is an <error> when it crashed
// (the signal, with the process's last stderr lines as <system-err>), and one "aggregate"
// testcase that fails when the batch misses an `expect:` bound on its means. Each episode's
// <system-out> has its scores and end, then the stderr lines its process wrote while it ran
// (the episode's "messages": SUMO's warnings), escaped for XML. The format is the
// one Jenkins, GitLab and junitparser read (testsuites > testsuite > testcase).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/experiment_config.hpp"

namespace sd {

// `summary` is a batch's summary.json; the bounds are the config's `expect:` and
// `expect.episode:`.
std::string JunitXml(const nlohmann::json& summary, const std::vector<ExpectBound>& aggregate_bounds,
                     const std::vector<ExpectBound>& episode_bounds);

// Writes JunitXml to `file` atomically; RuntimeFailure when it cannot.
void WriteJunit(const std::string& file, const nlohmann::json& summary,
                const std::vector<ExpectBound>& aggregate_bounds, const std::vector<ExpectBound>& episode_bounds);

}  // namespace sd
