#include "rl/policy_checkpoint.hpp"

#include <filesystem>

#include "core/config_error.hpp"

namespace sd {
namespace fs = std::filesystem;
using nlohmann::json;

json ShapeToJson(const PolicyShape& s) {
  return {{"channels", s.channels},         {"height", s.height},   {"width", s.width},
          {"measurements", s.measurements}, {"actions", s.actions}, {"init_concentration", s.init_concentration}};
}

PolicyShape ShapeFromJson(const json& j) {
  PolicyShape s;
  s.channels = j.at("channels").get<int>();
  s.height = j.at("height").get<int>();
  s.width = j.at("width").get<int>();
  s.measurements = j.at("measurements").get<int>();
  s.actions = j.at("actions").get<int>();
  s.init_concentration = j.value("init_concentration", 1.0);
  return s;
}

void SavePolicyCheckpoint(const std::string& path, RoachPolicy& policy, torch::optim::Optimizer* optimizer,
                          const PolicyCheckpoint& ckpt) {
  json meta = ckpt.meta;
  meta["format"] = kPpoCheckpointFormat;
  meta["version"] = kPpoCheckpointVersion;
  meta["network"] = "roach_ppo";
  meta["shape"] = ShapeToJson(policy->shape());
  torch::serialize::OutputArchive archive;
  archive.write("meta", c10::IValue(meta.dump()));
  torch::serialize::OutputArchive model;
  policy->save(model);
  archive.write("model", model);
  if (optimizer) {
    torch::serialize::OutputArchive opt;
    optimizer->save(opt);
    archive.write("optimizer", opt);
  }
  if (ckpt.torch_rng.defined()) archive.write("torch_rng", ckpt.torch_rng);
  const fs::path target(path);
  if (target.has_parent_path()) fs::create_directories(target.parent_path());
  const std::string tmp = path + ".tmp";
  archive.save_to(tmp);
  fs::rename(tmp, target);
}

namespace {

torch::serialize::InputArchive OpenArchive(const std::string& path) {
  if (!fs::exists(path))
    throw ConfigError(path, "checkpoint", "file not found", "give the path of a .pt written by `sumodrive train`");
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(path);
  } catch (const c10::Error& e) {
    throw ConfigError(path, "checkpoint", "cannot be read: truncated, or not a LibTorch archive",
                      "use last.pt or best.pt of a finished `sumodrive train` update");
  }
  return archive;
}

// Format, network, version and input shape (throws json::exception on a wrong JSON type).
void CheckMetaFields(const json& meta, const std::string& path) {
  if (meta.value("format", "") != kPpoCheckpointFormat || meta.value("network", "") != "roach_ppo")
    throw ConfigError(path, "checkpoint meta.network",
                      "is '" + meta.value("network", std::string("?")) + "', expected 'roach_ppo' (a PPO policy)",
                      "give a PPO checkpoint (agent_ppo.pt, runs/<run>/best.pt)");
  if (meta.value("version", 0) != kPpoCheckpointVersion)
    throw ConfigError(path, "checkpoint meta.version",
                      "is " + std::to_string(meta.value("version", 0)) + ", this build reads version " +
                          std::to_string(kPpoCheckpointVersion));
  const PolicyShape s = ShapeFromJson(meta.at("shape"));
  if (s.channels <= 0 || s.height <= 0 || s.width <= 0 || s.measurements <= 0 || s.actions <= 0)
    throw ConfigError(path, "checkpoint meta.shape", "has a size <= 0: " + s.Describe());
}

json ReadMeta(torch::serialize::InputArchive& archive, const std::string& path) {
  c10::IValue v;
  if (!archive.try_read("meta", v) || !v.isString())
    throw ConfigError(path, "checkpoint", "has no sumodrive metadata (not a sumodrive PPO checkpoint)",
                      "use a checkpoint written by `sumodrive train`");
  json meta;
  try {
    meta = json::parse(v.toStringRef());
  } catch (const json::exception& e) {
    throw ConfigError(path, "checkpoint meta", std::string("unreadable: ") + e.what());
  }
  // Found by fuzzing (tests/fuzz/policy_checkpoint_meta_fuzz.cpp): a field of another JSON
  // type made nlohmann's type_error escape; every field read later is checked here.
  try {
    if (!meta.is_object()) throw ConfigError(path, "checkpoint meta", "is not a JSON object");
    CheckMetaFields(meta, path);
  } catch (const json::exception& e) {
    throw ConfigError(path, "checkpoint meta", std::string("malformed: ") + e.what(),
                      "use a checkpoint written by `sumodrive train`");
  }
  return meta;
}

}  // namespace

PolicyCheckpoint ReadCheckpointMeta(const std::string& path) {
  auto archive = OpenArchive(path);
  PolicyCheckpoint c;
  c.meta = ReadMeta(archive, path);
  return c;
}

PolicyCheckpoint LoadPolicyCheckpoint(const std::string& path, RoachPolicy& policy,
                                      torch::optim::Optimizer* optimizer) {
  auto archive = OpenArchive(path);
  PolicyCheckpoint c;
  c.meta = ReadMeta(archive, path);
  const PolicyShape stored = ShapeFromJson(c.meta.at("shape"));
  const PolicyShape& want = policy->shape();
  if (stored.channels != want.channels || stored.height != want.height || stored.width != want.width ||
      stored.measurements != want.measurements || stored.actions != want.actions)
    throw ConfigError(path, "checkpoint shape",
                      "was trained for " + stored.Describe() + ", this run's observation gives " + want.Describe(),
                      "use the observation and bev settings it was trained with, or start a new run");
  // Load into a fresh network first so a failure leaves `policy` untouched.
  RoachPolicy staged(want);
  try {
    torch::serialize::InputArchive model;
    archive.read("model", model);
    staged->load(model);
  } catch (const c10::Error& e) {
    throw ConfigError(path, "checkpoint model", "parameters do not match the network (other architecture or damaged)");
  }
  {
    torch::NoGradGuard no_grad;
    auto src = staged->named_parameters(true);
    for (auto& p : policy->named_parameters(true)) p.value().copy_(src[p.key()]);
  }
  if (optimizer) {
    try {
      torch::serialize::InputArchive opt;
      archive.read("optimizer", opt);
      optimizer->load(opt);
    } catch (const c10::Error& e) {
      throw ConfigError(path, "checkpoint optimizer", "missing or damaged optimiser state; cannot resume from it");
    }
  }
  torch::Tensor rng;
  if (archive.try_read("torch_rng", rng)) c.torch_rng = rng;
  return c;
}

RoachPolicy LoadPolicyForInference(const std::string& path, torch::Device device, PolicyCheckpoint* out) {
  PolicyCheckpoint meta = ReadCheckpointMeta(path);
  RoachPolicy policy(ShapeFromJson(meta.meta.at("shape")));
  PolicyCheckpoint c = LoadPolicyCheckpoint(path, policy, nullptr);
  policy->to(device);
  policy->eval();
  if (out) *out = c;
  return policy;
}

void ExportPolicy(const std::string& in, const std::string& out) {
  PolicyCheckpoint c;
  RoachPolicy policy = LoadPolicyForInference(in, torch::kCPU, &c);
  c.torch_rng = torch::Tensor();
  SavePolicyCheckpoint(out, policy, nullptr, c);
}

}  // namespace sd
