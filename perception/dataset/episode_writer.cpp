#include "perception/dataset/episode_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "perception/dataset/hdf5_handle.hpp"
#include "perception/dataset/hdf5_series.hpp"

namespace sd {
namespace fs = std::filesystem;

namespace {

std::string Join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : " ") + x;
  return s;
}

void WriteStaticAttrs(hid_t file, const EpisodeMeta& m) {
  WriteAttr(file, "format", std::string(kDatasetFormatName));
  WriteAttr(file, "format_version", static_cast<std::int64_t>(kDatasetFormatVersion));
  WriteAttr(file, "episode", static_cast<std::int64_t>(m.episode));
  WriteAttr(file, "town", m.town);
  WriteAttr(file, "network", m.network);
  WriteAttr(file, "collection_seed", static_cast<std::int64_t>(m.collection_seed));
  WriteAttr(file, "episode_seed", static_cast<std::int64_t>(m.episode_seed));
  WriteAttr(file, "split", m.split);
  WriteAttr(file, "route", m.route);
  WriteAttr(file, "route_edges", m.route_edges);
  WriteAttr(file, "vehicles", static_cast<std::int64_t>(m.vehicles));
  WriteAttr(file, "pedestrians", static_cast<std::int64_t>(m.pedestrians));
  WriteAttr(file, "weather_preset", m.weather_preset);
  WriteAttr(file, "config", m.config);
  WriteAttr(file, "config_name", m.config_name);
  WriteAttr(file, "dt", m.dt);
  WriteAttr(file, "camera_names", Join(m.camera_names));
  WriteAttr(file, "camera_width", static_cast<std::int64_t>(m.camera_width));
  WriteAttr(file, "camera_height", static_cast<std::int64_t>(m.camera_height));
  WriteAttr(file, "bev_pixels_per_meter", m.bev_pixels_per_meter);
  if (!m.camera_rig.empty()) WriteAttr(file, "camera_rig", m.camera_rig);
}

void WriteRoute(hid_t file, const EpisodeMeta& m) {
  std::lock_guard<std::recursive_mutex> lock(Hdf5Mutex());
  H5Handle gcpl = NoTimesCreateProperties(H5P_GROUP_CREATE);
  H5Handle g(H5Gcreate2(file, "route", H5P_DEFAULT, gcpl.get(), H5P_DEFAULT));
  if (!g.valid()) throw std::runtime_error("HDF5: creating group 'route' failed");
  const hsize_t t = m.target_xy.size(), w = m.waypoints.size();
  WriteDataset(g.get(), "target_xy", H5T_NATIVE_DOUBLE, {t, 2}, m.target_xy.data());
  WriteDataset(g.get(), "target_latlon", H5T_NATIVE_DOUBLE, {t, 2}, m.target_latlon.data());
  WriteDataset(g.get(), "target_s", H5T_NATIVE_DOUBLE, {t}, m.target_s.data());
  WriteDataset(g.get(), "target_command", H5T_NATIVE_UINT8, {t}, m.target_command.data());
  WriteDataset(g.get(), "waypoints", H5T_NATIVE_DOUBLE, {w, 3}, m.waypoints.data());
}

}  // namespace

struct EpisodeWriter::Impl {
  H5Handle file;
  int cameras = 0;
  std::size_t bev_bytes = 0;
  std::uint64_t jpeg_bytes = 0;
  std::unique_ptr<H5Series> bev, jpeg, jpeg_offset, jpeg_size, measurements, gnss, imu, speed, pose, velocity, tick,
      target_index, target_gnss, target_ego, target_command, red_light, light_state, light_distance, weather, action,
      expert_action, perturbation;
  std::vector<std::uint64_t> offsets;
  std::vector<std::uint32_t> sizes;

  void CloseSeries() {
    for (auto* s : {&bev,         &jpeg,       &jpeg_offset,    &jpeg_size,   &measurements, &gnss,
                    &imu,         &speed,      &pose,           &velocity,    &tick,         &target_index,
                    &target_gnss, &target_ego, &target_command, &red_light,   &light_state,  &light_distance,
                    &weather,     &action,     &expert_action,  &perturbation})
      if (*s) (*s)->Close();
  }
};

EpisodeWriter::EpisodeWriter(std::string path, const EpisodeMeta& meta, EpisodeWriterOptions opt)
    : path_(std::move(path)), impl_(std::make_unique<Impl>()) {
  SilenceHdf5Errors();
  std::lock_guard<std::recursive_mutex> lock(Hdf5Mutex());
  const std::string tmp = temp_path();
  std::remove(tmp.c_str());
  H5Handle fcpl = NoTimesCreateProperties(H5P_FILE_CREATE);
  impl_->file = H5Handle(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
  if (!impl_->file.valid())
    throw std::runtime_error(tmp + ": cannot create the episode file (is the folder writable?)");
  const hid_t f = impl_->file.get();
  WriteStaticAttrs(f, meta);
  WriteRoute(f, meta);
  Impl& s = *impl_;
  s.cameras = static_cast<int>(meta.camera_names.size());
  const hsize_t c = static_cast<hsize_t>(s.cameras), k = opt.small_chunk;
  const int z = opt.small_deflate;
  s.bev_bytes = static_cast<std::size_t>(meta.bev_planes) * meta.bev_height * meta.bev_width;
  s.bev = std::make_unique<H5Series>(
      f, "bev", H5T_NATIVE_UINT8,
      std::vector<hsize_t>{static_cast<hsize_t>(meta.bev_planes), static_cast<hsize_t>(meta.bev_height),
                           static_cast<hsize_t>(meta.bev_width)},
      1, opt.bev_deflate);
  s.jpeg = std::make_unique<H5Series>(f, "camera_jpeg", H5T_NATIVE_UINT8, std::vector<hsize_t>{}, opt.jpeg_chunk, 0);
  s.jpeg_offset = std::make_unique<H5Series>(f, "camera_offset", H5T_NATIVE_UINT64, std::vector<hsize_t>{c}, k, z);
  s.jpeg_size = std::make_unique<H5Series>(f, "camera_size", H5T_NATIVE_UINT32, std::vector<hsize_t>{c}, k, z);
  auto series = [&](const char* name, hid_t type, std::vector<hsize_t> shape) {
    return std::make_unique<H5Series>(f, name, type, std::move(shape), k, z);
  };
  s.measurements = series("measurements", H5T_NATIVE_FLOAT, {6});
  s.gnss = series("gnss", H5T_NATIVE_DOUBLE, {3});
  s.imu = series("imu", H5T_NATIVE_DOUBLE, {5});
  s.speed = series("speed", H5T_NATIVE_DOUBLE, {});
  s.pose = series("pose", H5T_NATIVE_DOUBLE, {3});
  s.velocity = series("velocity", H5T_NATIVE_DOUBLE, {3});
  s.tick = series("tick", H5T_NATIVE_INT64, {});
  s.target_index = series("target_index", H5T_NATIVE_INT32, {});
  s.target_gnss = series("target_gnss", H5T_NATIVE_DOUBLE, {kDatasetTargets, 2});
  s.target_ego = series("target_ego", H5T_NATIVE_FLOAT, {kDatasetTargets, 2});
  s.target_command = series("target_command", H5T_NATIVE_UINT8, {kDatasetTargets});
  s.red_light = series("red_light", H5T_NATIVE_UINT8, {});
  s.light_state = series("light_state", H5T_NATIVE_UINT8, {});
  s.light_distance = series("light_distance", H5T_NATIVE_FLOAT, {});
  s.weather = series("weather", H5T_NATIVE_FLOAT, {6});
  s.action = series("action", H5T_NATIVE_FLOAT, {2});
  s.expert_action = series("expert_action", H5T_NATIVE_FLOAT, {2});
  s.perturbation = series("perturbation", H5T_NATIVE_UINT8, {});
  s.offsets.resize(c);
  s.sizes.resize(c);
}

EpisodeWriter::~EpisodeWriter() {
  if (finished_) return;
  try {
    impl_->CloseSeries();
  } catch (const std::exception&) {
    // The file is being discarded; a failed flush does not matter.
  }
  impl_->file.Close();
  std::remove(temp_path().c_str());
}

void EpisodeWriter::Append(const DatasetFrame& fr) {
  Impl& s = *impl_;
  if (static_cast<int>(fr.jpeg.size()) != s.cameras)
    throw std::invalid_argument("frame has " + std::to_string(fr.jpeg.size()) + " camera images, the episode " +
                                std::to_string(s.cameras));
  if (fr.bev.size() != s.bev_bytes)
    throw std::invalid_argument("frame BEV has " + std::to_string(fr.bev.size()) + " bytes, the episode " +
                                std::to_string(s.bev_bytes));
  s.bev->Append(fr.bev.data());
  for (int k = 0; k < s.cameras; ++k) {
    s.offsets[k] = s.jpeg_bytes;
    s.sizes[k] = static_cast<std::uint32_t>(fr.jpeg[k].size());
    if (!fr.jpeg[k].empty()) s.jpeg->Append(fr.jpeg[k].data(), fr.jpeg[k].size());
    s.jpeg_bytes += fr.jpeg[k].size();
  }
  s.jpeg_offset->Append(s.offsets.data());
  s.jpeg_size->Append(s.sizes.data());
  s.measurements->Append(fr.measurements.data());
  s.gnss->Append(fr.gnss.data());
  s.imu->Append(fr.imu.data());
  s.speed->Append(&fr.speed);
  s.pose->Append(fr.pose.data());
  s.velocity->Append(fr.velocity.data());
  s.tick->Append(&fr.tick);
  s.target_index->Append(&fr.target_index);
  s.target_gnss->Append(fr.target_gnss.data());
  s.target_ego->Append(fr.target_ego.data());
  s.target_command->Append(fr.target_command.data());
  s.red_light->Append(&fr.red_light);
  s.light_state->Append(&fr.light_state);
  s.light_distance->Append(&fr.light_distance);
  s.weather->Append(fr.weather.data());
  s.action->Append(fr.action.data());
  s.expert_action->Append(fr.expert_action.data());
  s.perturbation->Append(&fr.perturbation);
  ++frames_;
  red_light_frames_ += fr.red_light ? 1 : 0;
}

void EpisodeWriter::Abandon() {
  if (finished_) return;
  impl_->CloseSeries();
  impl_->file.Close();
  finished_ = true;
}

void EpisodeWriter::Finish(EpisodeMeta meta) {
  if (finished_) return;
  std::lock_guard<std::recursive_mutex> lock(Hdf5Mutex());
  impl_->CloseSeries();
  const hid_t f = impl_->file.get();
  meta.frames = frames_;
  meta.red_light_frames = red_light_frames_;
  WriteAttr(f, "frames", static_cast<std::int64_t>(meta.frames));
  WriteAttr(f, "truncated", static_cast<std::int64_t>(meta.truncated ? 1 : 0));
  WriteAttr(f, "end", meta.end);
  WriteAttr(f, "red_light_frames", static_cast<std::int64_t>(meta.red_light_frames));
  WriteAttr(f, "complete", static_cast<std::int64_t>(1));
  const bool flushed = H5Fflush(f, H5F_SCOPE_GLOBAL) >= 0;
  const bool closed = impl_->file.Close();
  if (!flushed || !closed) throw std::runtime_error(temp_path() + ": closing the episode file failed (disk full?)");
  const int fd = ::open(temp_path().c_str(), O_RDONLY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
  fs::rename(temp_path(), path_);
  finished_ = true;
}

}  // namespace sd
