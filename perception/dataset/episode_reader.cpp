#include "perception/dataset/episode_reader.hpp"

#include <filesystem>
#include <map>
#include <sstream>

#include "perception/dataset/episode_writer.hpp"
#include "perception/dataset/hdf5_handle.hpp"
#include "perception/dataset/hdf5_series.hpp"

namespace sd {

namespace {

// The per-frame datasets and their row shapes (after the frame axis); -1 = from the attributes.
struct SeriesSpec {
  const char* name;
  hid_t type;
  std::vector<long> row;
};

std::vector<std::string> Split(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  std::string w;
  while (in >> w) out.push_back(w);
  return out;
}

}  // namespace

struct EpisodeReader::Impl {
  H5Handle file;
  std::map<std::string, H5Handle> sets;
  hid_t Get(const char* name) const { return sets.at(name).get(); }
};

EpisodeReader::EpisodeReader(std::string path) : path_(std::move(path)), impl_(std::make_unique<Impl>()) {
  SilenceHdf5Errors();
  std::lock_guard<std::recursive_mutex> lock(Hdf5Mutex());
  if (!std::filesystem::exists(path_)) throw DatasetError(path_, "no such file");
  if (H5Fis_hdf5(path_.c_str()) <= 0) throw DatasetError(path_, "not an HDF5 file (truncated or corrupt)");
  impl_->file = H5Handle(H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (!impl_->file.valid()) throw DatasetError(path_, "HDF5 cannot open the file (truncated or corrupt)");
  const hid_t f = impl_->file.get();
  std::string format;
  std::int64_t version = 0, complete = 0, v = 0;
  if (!ReadAttr(f, "format", format) || format != kDatasetFormatName)
    throw DatasetError(path_, std::string("not a ") + kDatasetFormatName + " file (attribute 'format')");
  if (!ReadAttr(f, "format_version", version) || version != kDatasetFormatVersion)
    throw DatasetError(path_, "format_version " + std::to_string(version) + ", this reader reads " +
                                  std::to_string(kDatasetFormatVersion));
  if (!ReadAttr(f, "complete", complete) || complete != 1)
    throw DatasetError(path_, "the episode was not finished (no 'complete' attribute)");
  EpisodeMeta& m = meta_;
  auto need_str = [&](const char* name, std::string& out) {
    if (!ReadAttr(f, name, out)) throw DatasetError(path_, std::string("missing string attribute '") + name + "'");
  };
  auto need_int = [&](const char* name) {
    if (!ReadAttr(f, name, v)) throw DatasetError(path_, std::string("missing integer attribute '") + name + "'");
    return v;
  };
  auto need_double = [&](const char* name, double& out) {
    if (!ReadAttr(f, name, out)) throw DatasetError(path_, std::string("missing number attribute '") + name + "'");
  };
  m.format_version = static_cast<int>(version);
  m.episode = static_cast<int>(need_int("episode"));
  need_str("town", m.town);
  need_str("network", m.network);
  m.collection_seed = static_cast<std::uint64_t>(need_int("collection_seed"));
  m.episode_seed = static_cast<std::uint64_t>(need_int("episode_seed"));
  need_str("split", m.split);
  need_str("route", m.route);
  need_str("route_edges", m.route_edges);
  m.vehicles = static_cast<int>(need_int("vehicles"));
  m.pedestrians = static_cast<int>(need_int("pedestrians"));
  need_str("weather_preset", m.weather_preset);
  need_str("config", m.config);
  need_str("config_name", m.config_name);
  need_double("dt", m.dt);
  std::string names;
  need_str("camera_names", names);
  m.camera_names = Split(names);
  m.camera_width = static_cast<int>(need_int("camera_width"));
  m.camera_height = static_cast<int>(need_int("camera_height"));
  need_double("bev_pixels_per_meter", m.bev_pixels_per_meter);
  if (!ReadAttr(f, "camera_rig", m.camera_rig)) m.camera_rig.clear();  // optional (recorded since issue 6)
  m.frames = need_int("frames");
  m.truncated = need_int("truncated") != 0;
  need_str("end", m.end);
  m.red_light_frames = need_int("red_light_frames");

  std::vector<hsize_t> bev_shape;
  if (!DatasetShape(f, "bev", bev_shape) || bev_shape.size() != 4)
    throw DatasetError(path_, "dataset 'bev' is missing or not (frames, planes, height, width)");
  m.bev_planes = static_cast<int>(bev_shape[1]);
  m.bev_height = static_cast<int>(bev_shape[2]);
  m.bev_width = static_cast<int>(bev_shape[3]);
  const long c = static_cast<long>(m.camera_names.size());
  const std::vector<SeriesSpec> specs = {
      {"bev", H5T_NATIVE_UINT8, {m.bev_planes, m.bev_height, m.bev_width}},
      {"camera_offset", H5T_NATIVE_UINT64, {c}},
      {"camera_size", H5T_NATIVE_UINT32, {c}},
      {"measurements", H5T_NATIVE_FLOAT, {6}},
      {"gnss", H5T_NATIVE_DOUBLE, {3}},
      {"imu", H5T_NATIVE_DOUBLE, {5}},
      {"speed", H5T_NATIVE_DOUBLE, {}},
      {"pose", H5T_NATIVE_DOUBLE, {3}},
      {"velocity", H5T_NATIVE_DOUBLE, {3}},
      {"tick", H5T_NATIVE_INT64, {}},
      {"target_index", H5T_NATIVE_INT32, {}},
      {"target_gnss", H5T_NATIVE_DOUBLE, {kDatasetTargets, 2}},
      {"target_ego", H5T_NATIVE_FLOAT, {kDatasetTargets, 2}},
      {"target_command", H5T_NATIVE_UINT8, {kDatasetTargets}},
      {"red_light", H5T_NATIVE_UINT8, {}},
      {"light_state", H5T_NATIVE_UINT8, {}},
      {"light_distance", H5T_NATIVE_FLOAT, {}},
      {"weather", H5T_NATIVE_FLOAT, {6}},
      {"action", H5T_NATIVE_FLOAT, {2}},
      {"expert_action", H5T_NATIVE_FLOAT, {2}},
      {"perturbation", H5T_NATIVE_UINT8, {}},
  };
  for (const SeriesSpec& s : specs) {
    std::vector<hsize_t> shape;
    if (!DatasetShape(f, s.name, shape)) throw DatasetError(path_, std::string("missing dataset '") + s.name + "'");
    bool ok = shape.size() == s.row.size() + 1 && static_cast<std::int64_t>(shape[0]) == m.frames;
    for (std::size_t k = 0; ok && k < s.row.size(); ++k) ok = static_cast<long>(shape[k + 1]) == s.row[k];
    if (!ok)
      throw DatasetError(path_, std::string("dataset '") + s.name + "' does not have " + std::to_string(m.frames) +
                                    " rows of the documented shape (truncated or corrupt)");
    impl_->sets.emplace(s.name, H5Handle(H5Dopen2(f, s.name, H5P_DEFAULT)));
  }
  std::vector<hsize_t> jpeg_shape;
  if (!DatasetShape(f, "camera_jpeg", jpeg_shape) || jpeg_shape.size() != 1)
    throw DatasetError(path_, "missing dataset 'camera_jpeg'");
  impl_->sets.emplace("camera_jpeg", H5Handle(H5Dopen2(f, "camera_jpeg", H5P_DEFAULT)));
  // Route geometry.
  std::vector<hsize_t> t_shape, w_shape;
  if (!DatasetShape(f, "route/target_xy", t_shape) || t_shape.size() != 2 ||
      !DatasetShape(f, "route/waypoints", w_shape) || w_shape.size() != 2)
    throw DatasetError(path_, "missing or malformed group 'route'");
  const hsize_t t = t_shape[0], w = w_shape[0];
  m.target_xy.resize(t);
  m.target_latlon.resize(t);
  m.target_s.resize(t);
  m.target_command.resize(t);
  m.waypoints.resize(w);
  try {
    auto read_all = [&](const char* name, hid_t type, hsize_t n, void* out) {
      if (n == 0) return;
      H5Handle d(H5Dopen2(f, name, H5P_DEFAULT));
      if (!d.valid()) throw DatasetError(path_, std::string("missing dataset '") + name + "'");
      ReadRows(d.get(), name, type, 0, n, out);
    };
    read_all("route/target_xy", H5T_NATIVE_DOUBLE, t, m.target_xy.data());
    read_all("route/target_latlon", H5T_NATIVE_DOUBLE, t, m.target_latlon.data());
    read_all("route/target_s", H5T_NATIVE_DOUBLE, t, m.target_s.data());
    read_all("route/target_command", H5T_NATIVE_UINT8, t, m.target_command.data());
    read_all("route/waypoints", H5T_NATIVE_DOUBLE, w, m.waypoints.data());
  } catch (const std::runtime_error& e) {
    throw DatasetError(path_, e.what());
  }
}

EpisodeReader::~EpisodeReader() {
  std::lock_guard<std::recursive_mutex> lock(Hdf5Mutex());
  impl_->sets.clear();
  impl_->file.Close();
}

void EpisodeReader::Read(std::int64_t i, DatasetFrame& fr, bool with_bev, bool with_cameras) const {
  if (i < 0 || i >= meta_.frames)
    throw DatasetError(path_,
                       "frame " + std::to_string(i) + " out of range (" + std::to_string(meta_.frames) + " frames)");
  std::lock_guard<std::recursive_mutex> lock(Hdf5Mutex());
  const hsize_t r = static_cast<hsize_t>(i);
  try {
    auto row = [&](const char* name, hid_t type, void* out) { ReadRows(impl_->Get(name), name, type, r, 1, out); };
    fr.town = meta_.town;
    fr.episode = meta_.episode;
    const std::size_t c = meta_.camera_names.size();
    if (with_cameras) {
      std::vector<std::uint64_t> off(c);
      std::vector<std::uint32_t> size(c);
      row("camera_offset", H5T_NATIVE_UINT64, off.data());
      row("camera_size", H5T_NATIVE_UINT32, size.data());
      fr.jpeg.resize(c);
      for (std::size_t k = 0; k < c; ++k) {
        fr.jpeg[k].resize(size[k]);
        if (size[k] > 0)
          ReadRows(impl_->Get("camera_jpeg"), "camera_jpeg", H5T_NATIVE_UINT8, off[k], size[k], fr.jpeg[k].data());
      }
    } else {
      fr.jpeg.clear();
    }
    if (with_bev) {
      fr.bev.resize(static_cast<std::size_t>(meta_.bev_planes) * meta_.bev_height * meta_.bev_width);
      row("bev", H5T_NATIVE_UINT8, fr.bev.data());
    } else {
      fr.bev.clear();
    }
    row("measurements", H5T_NATIVE_FLOAT, fr.measurements.data());
    row("gnss", H5T_NATIVE_DOUBLE, fr.gnss.data());
    row("imu", H5T_NATIVE_DOUBLE, fr.imu.data());
    row("speed", H5T_NATIVE_DOUBLE, &fr.speed);
    row("pose", H5T_NATIVE_DOUBLE, fr.pose.data());
    row("velocity", H5T_NATIVE_DOUBLE, fr.velocity.data());
    row("tick", H5T_NATIVE_INT64, &fr.tick);
    row("target_index", H5T_NATIVE_INT32, &fr.target_index);
    row("target_gnss", H5T_NATIVE_DOUBLE, fr.target_gnss.data());
    row("target_ego", H5T_NATIVE_FLOAT, fr.target_ego.data());
    row("target_command", H5T_NATIVE_UINT8, fr.target_command.data());
    row("red_light", H5T_NATIVE_UINT8, &fr.red_light);
    row("light_state", H5T_NATIVE_UINT8, &fr.light_state);
    row("light_distance", H5T_NATIVE_FLOAT, &fr.light_distance);
    row("weather", H5T_NATIVE_FLOAT, fr.weather.data());
    row("action", H5T_NATIVE_FLOAT, fr.action.data());
    row("expert_action", H5T_NATIVE_FLOAT, fr.expert_action.data());
    row("perturbation", H5T_NATIVE_UINT8, &fr.perturbation);
  } catch (const DatasetError&) {
    throw;
  } catch (const std::exception& e) {
    throw DatasetError(path_, e.what());
  }
}

std::vector<std::uint8_t> EpisodeReader::RedLightLabels() const {
  std::vector<std::uint8_t> out(static_cast<std::size_t>(meta_.frames));
  if (out.empty()) return out;
  try {
    ReadRows(impl_->Get("red_light"), "red_light", H5T_NATIVE_UINT8, 0, out.size(), out.data());
  } catch (const std::exception& e) {
    throw DatasetError(path_, e.what());
  }
  return out;
}

}  // namespace sd
