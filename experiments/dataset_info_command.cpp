#include "experiments/dataset_info_command.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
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

}  // namespace

int RunDatasetInfo(const DatasetInfoOptions& opt) {
  DatasetReader reader(opt.dir, "all", opt.json);
  if (reader.size() == 0)
    throw DatasetError(opt.dir, "no readable episode (" + std::to_string(reader.skipped().size()) + " skipped)");
  // Counts over every frame (labels only).
  std::int64_t red = 0, frames = 0, bytes = 0;
  std::map<std::string, std::pair<int, std::int64_t>> towns, splits;
  int truncated = 0;
  for (int e = 0; e < reader.episodes(); ++e) {
    const EpisodeMeta& m = reader.episode_meta(e);
    for (std::uint8_t r : reader.episode(e).RedLightLabels()) red += r;
    frames += m.frames;
    towns[m.town].first += 1;
    towns[m.town].second += m.frames;
    splits[m.split].first += 1;
    splits[m.split].second += m.frames;
    truncated += m.truncated ? 1 : 0;
    std::error_code ec;
    bytes += static_cast<std::int64_t>(fs::file_size(reader.episode(e).path(), ec));
  }
  const double dt = reader.episode_meta(0).dt;
  // Pixel balance over sampled frames: share of pixels > 0 in the current-tick planes.
  const std::vector<std::int64_t> sample = SampleFrames(frames, opt.pixel_frames, static_cast<std::uint64_t>(opt.seed));
  const int current = bev::kHistory - 1;
  const std::map<std::string, int> planes = {{"road", bev::kRoad},
                                             {"lane", bev::kLane},
                                             {"vehicle", bev::kVehicles + current},
                                             {"pedestrian", bev::kPedestrians + current}};
  std::map<std::string, double> pixels;
  std::int64_t plane_pixels = 0, perturbed = 0, sampled = 0;
  DatasetFrame f;
  for (std::int64_t g : sample) {
    try {
      reader.Read(g, f, true, false);
    } catch (const DatasetError& e) {
      reader.Report(std::string(e.what()) + " (frame " + std::to_string(g) + " skipped)");
      continue;
    }
    const std::size_t plane = f.bev.size() / bev::kNumPlanes;
    for (const auto& [name, p] : planes) {
      const std::uint8_t* q = f.bev.data() + p * plane;
      pixels[name] += static_cast<double>(std::count_if(q, q + plane, [](std::uint8_t v) { return v > 0; }));
    }
    plane_pixels += static_cast<std::int64_t>(plane);
    perturbed += f.perturbation ? 1 : 0;
    ++sampled;
  }
  // Full read of every frame (checksums of every chunk).
  std::int64_t unreadable = 0;
  if (opt.verify) {
    for (std::int64_t g = 0; g < frames; ++g) {
      try {
        reader.Read(g, f, true, true);
      } catch (const DatasetError& e) {
        ++unreadable;
        reader.Report(std::string(e.what()) + " (frame " + std::to_string(g) + ")");
      }
    }
  }
  // Sample sheet.
  const std::string sheet = opt.sheet.empty() ? (fs::path(opt.dir) / "sample_sheet.png").string() : opt.sheet;
  std::vector<cv::Mat> rows;
  for (std::int64_t g : SampleFrames(frames, std::max(1, opt.samples), static_cast<std::uint64_t>(opt.seed) + 1)) {
    try {
      reader.Read(g, f, true, true);
      rows.push_back(SheetRow(f, reader.episode_meta(reader.Locate(g).first)));
    } catch (const DatasetError& e) {
      reader.Report(std::string(e.what()) + " (frame " + std::to_string(g) + " left off the sheet)");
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

  json j = {{"dir", opt.dir},
            {"frames", frames},
            {"episodes", reader.episodes()},
            {"hours", frames * dt / 3600.0},
            {"bytes", bytes},
            {"bytes_per_frame", frames > 0 ? static_cast<double>(bytes) / frames : 0.0},
            {"truncated_episodes", truncated},
            {"skipped", reader.skipped()},
            {"red_light_frames", red},
            {"red_light_fraction", frames > 0 ? static_cast<double>(red) / frames : 0.0},
            {"pixel_frames", sampled},
            {"perturbed_fraction", sampled > 0 ? static_cast<double>(perturbed) / sampled : 0.0},
            {"sample_sheet", sheet_written ? sheet : ""}};
  if (opt.verify) j["verify"] = {{"frames", frames}, {"unreadable", unreadable}};
  for (const auto& [name, n] : pixels) j["pixel_fraction"][name] = plane_pixels > 0 ? n / plane_pixels : 0.0;
  for (const auto& [town, c] : towns) j["towns"][town] = {{"episodes", c.first}, {"frames", c.second}};
  for (const auto& [split, c] : splits) j["splits"][split] = {{"episodes", c.first}, {"frames", c.second}};
  if (opt.json) {
    std::printf("%s\n", j.dump(1).c_str());
    return 0;
  }
  std::printf("dataset %s: %lld frames (%.2f h of driving at %.0f Hz) in %d episodes, %.1f MB (%.1f kB per frame)\n",
              opt.dir.c_str(), static_cast<long long>(frames), frames * dt / 3600.0, 1.0 / dt, reader.episodes(),
              bytes / 1e6, frames > 0 ? bytes / 1e3 / frames : 0.0);
  for (const auto& [split, c] : splits)
    std::printf("  %-10s %8lld frames  %4d episodes  (%.1f %% of frames)\n", split.c_str(),
                static_cast<long long>(c.second), c.first, 100.0 * c.second / frames);
  for (const auto& [town, c] : towns)
    std::printf("  %-10s %8lld frames  %4d episodes\n", town.c_str(), static_cast<long long>(c.second), c.first);
  std::printf("  truncated episodes: %d; skipped files or frames: %zu\n", truncated, reader.skipped().size());
  std::printf("  red-light frames: %lld (%.2f %% of all frames)\n", static_cast<long long>(red),
              frames > 0 ? 100.0 * red / frames : 0.0);
  std::printf("  pixels > 0 in the current BEV planes (over %lld sampled frames):", static_cast<long long>(sampled));
  for (const char* name : {"road", "lane", "vehicle", "pedestrian"})
    std::printf(" %s %.3f %%", name, 100.0 * j["pixel_fraction"][name].get<double>());
  std::printf("\n  perturbed frames: %.1f %% (sampled)\n", 100.0 * j["perturbed_fraction"].get<double>());
  if (opt.verify)
    std::printf("  verify: %lld frames read in full, %lld unreadable\n", static_cast<long long>(frames),
                static_cast<long long>(unreadable));
  std::printf("  sample sheet: %s\n", sheet_written ? sheet.c_str() : "(not written)");
  return 0;
}

}  // namespace sd
