#include "experiments/dataset_info_command.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "perception/dataset/camera_codec.hpp"
#include "perception/dataset/dataset_error.hpp"
#include "perception/dataset/dataset_reader.hpp"
#include "perception/dataset/dataset_split.hpp"
#include "render/bev/bev_spec.hpp"
#include "render/viz/color_bev.hpp"

namespace sd {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// `count` distinct frame indices of [0, n), sorted, drawn from `seed` (all when count >= n).
std::vector<std::int64_t> SampleFrames(std::int64_t n, std::int64_t count, std::uint64_t seed) {
  std::vector<std::int64_t> all(static_cast<std::size_t>(n));
  for (std::int64_t i = 0; i < n; ++i) all[i] = i;
  if (count <= 0 || count >= n) return all;
  std::mt19937_64 rng(SplitMix64(seed));
  for (std::int64_t i = 0; i < count; ++i) std::swap(all[i], all[i + static_cast<std::int64_t>(rng() % (n - i))]);
  all.resize(count);
  std::sort(all.begin(), all.end());
  return all;
}

// Cameras (left to right by name: left, front, right, then others) and the colour BEV.
cv::Mat SheetRow(const DatasetFrame& f, const EpisodeMeta& m) {
  const int w = m.camera_width, h = m.camera_height;
  std::vector<int> order;
  for (const char* name : {"left", "front", "right"})
    for (int k = 0; k < static_cast<int>(m.camera_names.size()); ++k)
      if (m.camera_names[k] == name) order.push_back(k);
  for (int k = 0; k < static_cast<int>(m.camera_names.size()); ++k)
    if (std::find(order.begin(), order.end(), k) == order.end()) order.push_back(k);
  const int bev_side = h + 28;  // the cameras, then a line of text
  cv::Mat row(bev_side, w * static_cast<int>(order.size()) + bev_side, CV_8UC3, cv::Scalar(0, 0, 0));
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(w) * h * 3);
  for (std::size_t slot = 0; slot < order.size(); ++slot) {
    const int k = order[slot];
    if (!DecodeJpeg(f.jpeg[k], w, h, rgb.data())) continue;
    cv::Mat bgr;
    cv::cvtColor(cv::Mat(h, w, CV_8UC3, rgb.data()), bgr, cv::COLOR_RGB2BGR);
    bgr.copyTo(row(cv::Rect(static_cast<int>(slot) * w, 0, w, h)));
    cv::putText(row, m.camera_names[k], {static_cast<int>(slot) * w + 6, h - 8}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
                {255, 255, 255}, 1, cv::LINE_AA);
  }
  BevSpec spec = m.bev_width == 192 && m.bev_pixels_per_meter == 5.0
                     ? DefaultBevSpec()
                     : ScaledBevSpec(m.bev_width, m.bev_pixels_per_meter);
  cv::Mat bev = ColorBev(f.bev.data(), spec, 1), bev_big;
  cv::resize(bev, bev_big, {bev_side, bev_side}, 0, 0, cv::INTER_AREA);
  bev_big.copyTo(row(cv::Rect(w * static_cast<int>(order.size()), 0, bev_side, bev_side)));
  char text[200];
  std::snprintf(text, sizeof(text), "%s ep %d tick %lld  v %.1f m/s  red light %d  light %d  %s", f.town.c_str(),
                f.episode, static_cast<long long>(f.tick), f.speed, f.red_light, f.light_state,
                m.weather_preset.c_str());
  cv::putText(row, text, {8, h + 22}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {255, 255, 255}, 1, cv::LINE_AA);
  return row;
}

// Counts over every frame of a dataset (labels only).
struct DatasetCounts {
  std::int64_t red = 0, frames = 0, bytes = 0;
  std::map<std::string, std::pair<int, std::int64_t>> towns, splits;  // episodes, frames
  int truncated = 0;
};

// Pixel balance over sampled frames: pixels > 0 in the current-tick planes, per plane name.
struct PixelBalance {
  std::map<std::string, double> pixels;
  std::int64_t plane_pixels = 0, perturbed = 0, sampled = 0;
};

// One run of `dataset-info`: the counts, the pixel balance, the optional full verification and
// the sample sheet, in that order (all reads through one frame buffer), then the report.
class DatasetInfo {
 public:
  // DatasetError when the folder holds no readable episode.
  explicit DatasetInfo(const DatasetInfoOptions& opt) : opt_(opt), reader_(opt.dir, "all", opt.json) {
    if (reader_.size() == 0)
      throw DatasetError(opt.dir, "no readable episode (" + std::to_string(reader_.skipped().size()) + " skipped)");
  }

  int Run() {
    const DatasetCounts counts = CountEpisodes();
    const PixelBalance balance = MeasurePixelBalance(counts.frames);
    const std::int64_t unreadable = opt_.verify ? CountUnreadable(counts.frames) : 0;
    const std::string sheet = opt_.sheet.empty() ? (fs::path(opt_.dir) / "sample_sheet.png").string() : opt_.sheet;
    const bool sheet_written = WriteSampleSheet(counts.frames, sheet);
    json j = Summary(counts, balance, unreadable, sheet_written ? sheet : "");
    if (opt_.json) {
      std::printf("%s\n", j.dump(1).c_str());
      return 0;
    }
    PrintText(counts, balance, unreadable, sheet_written ? sheet.c_str() : "(not written)", j);
    return 0;
  }

 private:
  DatasetCounts CountEpisodes() const {
    DatasetCounts c;
    for (int e = 0; e < reader_.episodes(); ++e) {
      const EpisodeMeta& m = reader_.episode_meta(e);
      for (std::uint8_t r : reader_.episode(e).RedLightLabels()) c.red += r;
      c.frames += m.frames;
      c.towns[m.town].first += 1;
      c.towns[m.town].second += m.frames;
      c.splits[m.split].first += 1;
      c.splits[m.split].second += m.frames;
      c.truncated += m.truncated ? 1 : 0;
      std::error_code ec;
      c.bytes += static_cast<std::int64_t>(fs::file_size(reader_.episode(e).path(), ec));
    }
    return c;
  }

  PixelBalance MeasurePixelBalance(std::int64_t frames) {
    const std::vector<std::int64_t> sample =
        SampleFrames(frames, opt_.pixel_frames, static_cast<std::uint64_t>(opt_.seed));
    const int current = bev::kHistory - 1;
    const std::map<std::string, int> planes = {{"road", bev::kRoad},
                                               {"lane", bev::kLane},
                                               {"vehicle", bev::kVehicles + current},
                                               {"pedestrian", bev::kPedestrians + current}};
    PixelBalance b;
    for (std::int64_t g : sample) {
      try {
        reader_.Read(g, f_, true, false);
      } catch (const DatasetError& e) {
        reader_.Report(std::string(e.what()) + " (frame " + std::to_string(g) + " skipped)");
        continue;
      }
      const std::size_t plane = f_.bev.size() / bev::kNumPlanes;
      for (const auto& [name, p] : planes) {
        const std::uint8_t* q = f_.bev.data() + p * plane;
        b.pixels[name] += static_cast<double>(std::count_if(q, q + plane, [](std::uint8_t v) { return v > 0; }));
      }
      b.plane_pixels += static_cast<std::int64_t>(plane);
      b.perturbed += f_.perturbation ? 1 : 0;
      ++b.sampled;
    }
    return b;
  }

  // Full read of every frame (checksums of every chunk): the number that cannot be read.
  std::int64_t CountUnreadable(std::int64_t frames) {
    std::int64_t unreadable = 0;
    for (std::int64_t g = 0; g < frames; ++g) {
      try {
        reader_.Read(g, f_, true, true);
      } catch (const DatasetError& e) {
        ++unreadable;
        reader_.Report(std::string(e.what()) + " (frame " + std::to_string(g) + ")");
      }
    }
    return unreadable;
  }

  // A row per sampled frame, written atomically to `sheet`; false when nothing was written.
  bool WriteSampleSheet(std::int64_t frames, const std::string& sheet) {
    std::vector<cv::Mat> rows;
    for (std::int64_t g : SampleFrames(frames, std::max(1, opt_.samples), static_cast<std::uint64_t>(opt_.seed) + 1)) {
      try {
        reader_.Read(g, f_, true, true);
        rows.push_back(SheetRow(f_, reader_.episode_meta(reader_.Locate(g).first)));
      } catch (const DatasetError& e) {
        reader_.Report(std::string(e.what()) + " (frame " + std::to_string(g) + " left off the sheet)");
      }
    }
    bool sheet_written = false;
    if (!rows.empty()) {
      cv::Mat img;
      cv::vconcat(rows, img);
      const std::string tmp = sheet + ".tmp.png";
      sheet_written = cv::imwrite(tmp, img);
      if (sheet_written) fs::rename(tmp, sheet);
    }
    return sheet_written;
  }

  // The JSON report; `sheet` is "" when no sample sheet was written.
  json Summary(const DatasetCounts& c, const PixelBalance& b, std::int64_t unreadable, const std::string& sheet) const {
    const std::int64_t frames = c.frames;
    const double dt = reader_.episode_meta(0).dt;
    json j = {{"dir", opt_.dir},
              {"frames", frames},
              {"episodes", reader_.episodes()},
              {"hours", frames * dt / 3600.0},
              {"bytes", c.bytes},
              {"bytes_per_frame", frames > 0 ? static_cast<double>(c.bytes) / frames : 0.0},
              {"truncated_episodes", c.truncated},
              {"skipped", reader_.skipped()},
              {"red_light_frames", c.red},
              {"red_light_fraction", frames > 0 ? static_cast<double>(c.red) / frames : 0.0},
              {"pixel_frames", b.sampled},
              {"perturbed_fraction", b.sampled > 0 ? static_cast<double>(b.perturbed) / b.sampled : 0.0},
              {"sample_sheet", sheet}};
    if (opt_.verify) j["verify"] = {{"frames", frames}, {"unreadable", unreadable}};
    for (const auto& [name, n] : b.pixels) j["pixel_fraction"][name] = b.plane_pixels > 0 ? n / b.plane_pixels : 0.0;
    for (const auto& [town, n] : c.towns) j["towns"][town] = {{"episodes", n.first}, {"frames", n.second}};
    for (const auto& [split, n] : c.splits) j["splits"][split] = {{"episodes", n.first}, {"frames", n.second}};
    return j;
  }

  // The text report; the fractions are read from the JSON report `j`.
  void PrintText(const DatasetCounts& c, const PixelBalance& b, std::int64_t unreadable, const char* sheet,
                 json& j) const {
    const std::int64_t frames = c.frames, red = c.red, bytes = c.bytes;
    const double dt = reader_.episode_meta(0).dt;
    std::printf("dataset %s: %lld frames (%.2f h of driving at %.0f Hz) in %d episodes, %.1f MB (%.1f kB per frame)\n",
                opt_.dir.c_str(), static_cast<long long>(frames), frames * dt / 3600.0, 1.0 / dt, reader_.episodes(),
                bytes / 1e6, frames > 0 ? bytes / 1e3 / frames : 0.0);
    for (const auto& [split, n] : c.splits)
      std::printf("  %-10s %8lld frames  %4d episodes  (%.1f %% of frames)\n", split.c_str(),
                  static_cast<long long>(n.second), n.first, 100.0 * n.second / frames);
    for (const auto& [town, n] : c.towns)
      std::printf("  %-10s %8lld frames  %4d episodes\n", town.c_str(), static_cast<long long>(n.second), n.first);
    std::printf("  truncated episodes: %d; skipped files or frames: %zu\n", c.truncated, reader_.skipped().size());
    std::printf("  red-light frames: %lld (%.2f %% of all frames)\n", static_cast<long long>(red),
                frames > 0 ? 100.0 * red / frames : 0.0);
    std::printf("  pixels > 0 in the current BEV planes (over %lld sampled frames):",
                static_cast<long long>(b.sampled));
    for (const char* name : {"road", "lane", "vehicle", "pedestrian"})
      std::printf(" %s %.3f %%", name, 100.0 * j["pixel_fraction"][name].get<double>());
    std::printf("\n  perturbed frames: %.1f %% (sampled)\n", 100.0 * j["perturbed_fraction"].get<double>());
    if (opt_.verify)
      std::printf("  verify: %lld frames read in full, %lld unreadable\n", static_cast<long long>(frames),
                  static_cast<long long>(unreadable));
    std::printf("  sample sheet: %s\n", sheet);
  }

  const DatasetInfoOptions& opt_;
  DatasetReader reader_;
  DatasetFrame f_;  // the one frame buffer of every read
};

}  // namespace

int RunDatasetInfo(const DatasetInfoOptions& opt) { return DatasetInfo(opt).Run(); }

void AddDatasetInfoCommand(CLI::App& app, int* exit_status) {
  auto info = std::make_shared<DatasetInfoOptions>();
  auto* di = app.add_subcommand("dataset-info", "counts, class balance and a sample sheet PNG of a driving dataset");
  di->add_option("dir", info->dir, "dataset folder")->required();
  di->add_option("--sheet", info->sheet, "sample sheet PNG (default DIR/sample_sheet.png)");
  di->add_option("--samples", info->samples, "frames on the sample sheet")->default_val(6)->check(CLI::PositiveNumber);
  di->add_option("--pixel-frames", info->pixel_frames, "frames sampled for the pixel balance (0 = all)")
      ->default_val(2000)
      ->check(CLI::NonNegativeNumber);
  di->add_option("--seed", info->seed, "seed of the sampled frames")->default_val(0);
  di->add_flag("--json", info->json, "print one JSON object");
  di->add_flag("--verify", info->verify, "read every frame in full (all checksums) and count unreadable ones");
  di->callback([info, exit_status] { *exit_status = RunDatasetInfo(*info); });
}

}  // namespace sd
