#include "perception/perception_checkpoint.hpp"

#include <filesystem>

#include "core/config_error.hpp"
#include "perception/perception_task_factory.hpp"

namespace sd {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const char* kHint = "use a .pt written by `sumodrive train-perception` (or experiments/models/)";

torch::serialize::InputArchive OpenArchive(const std::string& path) {
  if (!fs::exists(path)) throw ConfigError(path, "checkpoint", "file not found", kHint);
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(path);
  } catch (const c10::Error&) {
    throw ConfigError(path, "checkpoint", "cannot be read: truncated, or not a LibTorch archive", kHint);
  }
  return archive;
}

// Format, version, model type and model record (throws json::exception on a wrong JSON type).
void CheckMetaFields(const json& meta, const std::string& path) {
  const std::string format = meta.value("format", "");
  if (format != kPerceptionCheckpointFormat)
    throw ConfigError(path, "checkpoint format",
                      "is '" + format + "', expected '" + kPerceptionCheckpointFormat +
                          "' (a PPO policy checkpoint is 'sumodrive-ppo')",
                      kHint);
  if (meta.value("version", 0) > kPerceptionCheckpointVersion)
    throw ConfigError(path, "checkpoint version",
                      "is " + std::to_string(meta.value("version", 0)) + ", this build reads up to " +
                          std::to_string(kPerceptionCheckpointVersion),
                      "use a newer sumodrive");
  if (!meta.at("model_type").is_string() || !meta.at("model").is_object())
    throw ConfigError(path, "checkpoint meta.model", "needs a string 'model_type' and an object 'model'", kHint);
}

json ReadMeta(torch::serialize::InputArchive& archive, const std::string& path) {
  c10::IValue v;
  if (!archive.try_read("meta", v) || !v.isString())
    throw ConfigError(path, "checkpoint", "has no sumodrive metadata (not a sumodrive perception checkpoint)", kHint);
  json meta;
  try {
    meta = json::parse(v.toStringRef());
  } catch (const json::exception& e) {
    throw ConfigError(path, "checkpoint meta", std::string("unreadable: ") + e.what(), kHint);
  }
  // Found by fuzzing (tests/fuzz/perception_checkpoint_meta_fuzz.cpp): a field of another
  // JSON type made nlohmann's type_error escape; every field read later is checked here.
  try {
    if (!meta.is_object()) throw ConfigError(path, "checkpoint meta", "is not a JSON object", kHint);
    CheckMetaFields(meta, path);
  } catch (const json::exception& e) {
    throw ConfigError(path, "checkpoint meta", std::string("malformed: ") + e.what(), kHint);
  }
  return meta;
}

// Every parameter and buffer by its dotted name.
std::vector<std::pair<std::string, torch::Tensor>> NamedTensors(torch::nn::Module& m) {
  std::vector<std::pair<std::string, torch::Tensor>> out;
  for (const auto& p : m.named_parameters(true)) out.emplace_back("p." + p.key(), p.value());
  for (const auto& b : m.named_buffers(true)) out.emplace_back("b." + b.key(), b.value());
  return out;
}

}  // namespace

void SavePerceptionCheckpoint(const std::string& path, PerceptionTask& task, torch::optim::Optimizer* optimizer,
                              const json& training, bool half) {
  json meta;
  meta["format"] = kPerceptionCheckpointFormat;
  meta["version"] = kPerceptionCheckpointVersion;
  meta["model_type"] = task.model_type();
  meta["model"] = task.ModelMeta();
  meta["training"] = training;
  meta["dtype"] = half ? "float16" : "float32";
  torch::serialize::OutputArchive archive;
  archive.write("meta", c10::IValue(meta.dump()));
  torch::serialize::OutputArchive tensors;
  {
    torch::NoGradGuard no_grad;
    for (auto& [name, t] : NamedTensors(*task.module())) {
      torch::Tensor cpu = t.detach().to(torch::kCPU);
      if (half && cpu.is_floating_point()) cpu = cpu.to(torch::kHalf);
      tensors.write(name, cpu);
    }
  }
  archive.write("tensors", tensors);
  if (optimizer) {
    torch::serialize::OutputArchive opt;
    optimizer->save(opt);
    archive.write("optimizer", opt);
  }
  const fs::path target(path);
  if (target.has_parent_path()) fs::create_directories(target.parent_path());
  const std::string tmp = path + ".tmp";
  archive.save_to(tmp);
  fs::rename(tmp, target);
}

json ReadPerceptionMeta(const std::string& path) {
  auto archive = OpenArchive(path);
  return ReadMeta(archive, path);
}

json LoadPerceptionCheckpoint(const std::string& path, PerceptionTask& task, torch::optim::Optimizer* optimizer) {
  auto archive = OpenArchive(path);
  json meta = ReadMeta(archive, path);
  const std::string type = meta.value("model_type", "");
  if (type != task.model_type())
    throw ConfigError(path, "model_type", "is a '" + type + "' model, expected '" + task.model_type() + "'",
                      "pass a checkpoint of --model " + type + ", or a " + task.model_type() + " checkpoint");
  task.CheckCompatible(meta.at("model"), path);
  torch::serialize::InputArchive tensors;
  if (!archive.try_read("tensors", tensors)) throw ConfigError(path, "tensors", "missing from the checkpoint", kHint);
  // Read everything first, check names and shapes, then copy: nothing is loaded half-way.
  auto named = NamedTensors(*task.module());
  std::vector<torch::Tensor> read(named.size());
  for (std::size_t i = 0; i < named.size(); ++i) {
    const auto& [name, t] = named[i];
    if (!tensors.try_read(name, read[i]))
      throw ConfigError(path, name, "missing from the checkpoint (the network differs)", kHint);
    if (read[i].sizes() != t.sizes()) {
      std::ostringstream os;
      os << "has shape " << read[i].sizes() << ", this model's is " << t.sizes();
      throw ConfigError(path, name, os.str(), "use the model config the checkpoint was trained with");
    }
  }
  {
    torch::NoGradGuard no_grad;
    for (std::size_t i = 0; i < named.size(); ++i) named[i].second.copy_(read[i].to(named[i].second.options()));
  }
  if (optimizer) {
    torch::serialize::InputArchive opt;
    if (archive.try_read("optimizer", opt)) optimizer->load(opt);
  }
  return meta;
}

std::pair<int, int> LoadMatchingTensors(const std::string& path, PerceptionTask& task) {
  auto archive = OpenArchive(path);
  ReadMeta(archive, path);
  torch::serialize::InputArchive tensors;
  if (!archive.try_read("tensors", tensors)) throw ConfigError(path, "tensors", "missing from the checkpoint", kHint);
  auto named = NamedTensors(*task.module());
  int copied = 0;
  torch::NoGradGuard no_grad;
  for (auto& [name, t] : named) {
    torch::Tensor v;
    if (!tensors.try_read(name, v) || v.sizes() != t.sizes()) continue;
    t.copy_(v.to(t.options()));
    ++copied;
  }
  return {copied, static_cast<int>(named.size())};
}

std::unique_ptr<PerceptionTask> LoadPerceptionModel(const std::string& path, const std::string& expected_type,
                                                    torch::Device device) {
  const json meta = ReadPerceptionMeta(path);
  const std::string type = meta.value("model_type", "");
  if (!expected_type.empty() && type != expected_type)
    throw ConfigError(path, "model_type", "is a '" + type + "' model, expected '" + expected_type + "'",
                      "pass a " + expected_type + " checkpoint (experiments/models/ holds one of each)");
  auto task = MakePerceptionTask(type, meta.at("model").value("config", json::object()), path);
  task->module()->to(device);
  LoadPerceptionCheckpoint(path, *task);
  task->module()->eval();
  return task;
}

void ExportPerceptionModel(const std::string& in, const std::string& out, bool half) {
  const json meta = ReadPerceptionMeta(in);
  auto task = LoadPerceptionModel(in, "");
  json training = meta.value("training", json::object());
  training.erase("rng");
  training["exported_from"] = in;
  SavePerceptionCheckpoint(out, *task, nullptr, training, half);
}

}  // namespace sd
