// Helpers of the predictor tests: a tiny camera dataset on disk (SPEC's three-camera rig at a
// small image size, recorded in the files; the full 15 x 192 x 192 BEV) whose labels follow
// from its images, so a model can fit it, plus a small BEV model config that trains in seconds.
#pragma once

#include <nlohmann/json.hpp>
#include <random>

#include "dataset/dataset_test_data.hpp"
#include "perception/camera_rig_json.hpp"
#include "perception/dataset/camera_codec.hpp"

namespace sd_test {

constexpr int kCamW = 64, kCamH = 32;

inline sd::CameraRig SmallRig() {
  sd::CameraRig rig = sd::DefaultCameraRig();
  for (auto& c : rig.cameras) {
    c.width = kCamW;
    c.height = kCamH;
  }
  return rig;
}

// Frame k of `kind` (0 or 1): the road is the left or the right half of the BEV, the front
// camera's lower half is bright on the same side; red_light = kind.
inline sd::DatasetFrame CameraFrame(int kind, std::int64_t tick, std::mt19937_64& rng) {
  sd::DatasetFrame f;
  f.tick = tick;
  f.bev.assign(15 * 192 * 192, 0);
  for (int r = 0; r < 192; ++r)
    for (int c = 0; c < 192; ++c) {
      if ((c < 96) == (kind == 0)) f.bev[0 * 192 * 192 + r * 192 + c] = 255;  // road
      if (c == 96 || c == 97) f.bev[2 * 192 * 192 + r * 192 + c] = 255;       // lane marking
      if (kind == 0 && c >= 80 && c < 112 && r > 40 && r < 120) f.bev[1 * 192 * 192 + r * 192 + c] = 255;  // route
    }
  std::uniform_int_distribution<int> noise(0, 20);
  for (int k = 0; k < 3; ++k) {
    std::vector<std::uint8_t> rgb(kCamW * kCamH * 3);
    for (int y = 0; y < kCamH; ++y)
      for (int x = 0; x < kCamW; ++x) {
        const bool bright = y > kCamH / 2 && ((x < kCamW / 2) == (kind == 0));
        const bool red = kind == 1 && k == 0 && y < 8 && x > 28 && x < 36;
        std::uint8_t* p = &rgb[(y * kCamW + x) * 3];
        p[0] = static_cast<std::uint8_t>((red ? 230 : bright ? 200 : 60) + noise(rng));
        p[1] = static_cast<std::uint8_t>((red ? 10 : bright ? 200 : 60) + noise(rng));
        p[2] = static_cast<std::uint8_t>((red ? 10 : bright ? 200 : 60) + noise(rng));
      }
    f.jpeg.push_back(sd::EncodeJpeg(rgb.data(), kCamW, kCamH, 95));
  }
  f.target_ego = {5, kind ? -2.f : 2.f, 10, 0, 15, 0, 20, 0, 25, 0};
  f.red_light = static_cast<std::uint8_t>(kind);
  return f;
}

// `episodes` episodes of `frames` frames alternating kinds; the last episode is validation.
inline void WriteCameraDataset(const fs::path& dir, int episodes, int frames, std::uint64_t seed = 3) {
  std::mt19937_64 rng(seed);
  sd::DatasetIndex index;
  index.config_name = "test";
  index.config_hash = sd::TextHash("camera");
  index.seed = 1;
  index.target_frames = static_cast<std::int64_t>(episodes) * frames;
  index.towns = {"town01"};
  index.complete = true;
  for (int e = 0; e < episodes; ++e) {
    sd::EpisodeMeta m = SmallMeta(e, e == episodes - 1 ? "validation" : "train");
    m.camera_names = {"front", "left", "right"};
    m.camera_width = kCamW;
    m.camera_height = kCamH;
    m.camera_rig = sd::CameraRigToJson(SmallRig()).dump();
    m.bev_height = m.bev_width = 192;
    sd::EpisodeWriter w((dir / sd::EpisodeFileName(e)).string(), m);
    for (int i = 0; i < frames; ++i) w.Append(CameraFrame((i + e) % 2, i, rng));
    m.end = "completed";
    w.Finish(m);
    AddToIndex(index, e, m, frames);
  }
  index.Save((dir / "index.json").string());
}

// A BEV model small enough to train in a test, for SmallRig's 64 x 32 images.
inline nlohmann::json SmallBevConfig() {
  return {{"classes", {"road", "lane"}},
          {"input_width", kCamW},
          {"input_height", kCamH},
          {"encoder_channels", {8, 8, 16, 16}},
          {"coarse_channels", 8},
          {"fine_channels", 8},
          {"decoder_channels", {8, 16, 16}},
          {"refine_channels", 8},
          {"augment", false},
          {"cameras", sd::CameraRigToJson(SmallRig())}};
}

}  // namespace sd_test
