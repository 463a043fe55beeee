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

// Throws unless `f` is a finished file of this format and version; returns the version.
std::int64_t CheckFormat(hid_t f, const std::string& path) {
  std::string format;
  std::int64_t version = 0, complete = 0;
  if (!ReadAttr(f, "format", format) || format != kDatasetFormatName)
    throw DatasetError(path, std::string("not a ") + kDatasetFormatName + " file (attribute 'format')");
  if (!ReadAttr(f, "format_version", version) || version != kDatasetFormatVersion)
    throw DatasetError(path, "format_version " + std::to_string(version) + ", this reader reads " +
                                 std::to_string(kDatasetFormatVersion));
  if (!ReadAttr(f, "complete", complete) || complete != 1)
    throw DatasetError(path, "the episode was not finished (no 'complete' attribute)");
  return version;
}

// Reads the attributes the format requires of file `f`; a missing one is a DatasetError
// naming it.
class RequiredAttributes {
 public:
  RequiredAttributes(hid_t f, const std::string& path) : f_(f), path_(path) {}
  void String(const char* name, std::string& out) const {
    if (!ReadAttr(f_, name, out)) throw DatasetError(path_, std::string("missing string attribute '") + name + "'");
  }
  std::int64_t Int(const char* name) {
    if (!ReadAttr(f_, name, v_)) throw DatasetError(path_, std::string("missing integer attribute '") + name + "'");
    return v_;
  }
  void Double(const char* name, double& out) const {
    if (!ReadAttr(f_, name, out)) throw DatasetError(path_, std::string("missing number attribute '") + name + "'");
  }

 private:
  hid_t f_;
  const std::string& path_;
  std::int64_t v_ = 0;
};

// The episode's constants from the attributes of file `f` (all but the format version and
// the BEV's shape).
void ReadAttributes(hid_t f, const std::string& path, EpisodeMeta& m) {
  RequiredAttributes need(f, path);
  m.episode = static_cast<int>(need.Int("episode"));
  need.String("town", m.town);
  need.String("network", m.network);
  m.collection_seed = static_cast<std::uint64_t>(need.Int("collection_seed"));
  m.episode_seed = static_cast<std::uint64_t>(need.Int("episode_seed"));
  need.String("split", m.split);
  need.String("route", m.route);
  need.String("route_edges", m.route_edges);
  m.vehicles = static_cast<int>(need.Int("vehicles"));
  m.pedestrians = static_cast<int>(need.Int("pedestrians"));
  need.String("weather_preset", m.weather_preset);
  need.String("config", m.config);
  need.String("config_name", m.config_name);
  need.Double("dt", m.dt);
  std::string names;
  need.String("camera_names", names);
  m.camera_names = Split(names);
  m.camera_width = static_cast<int>(need.Int("camera_width"));
  m.camera_height = static_cast<int>(need.Int("camera_height"));
  need.Double("bev_pixels_per_meter", m.bev_pixels_per_meter);
  if (!ReadAttr(f, "camera_rig", m.camera_rig)) m.camera_rig.clear();  // optional (recorded since issue 6)
  m.frames = need.Int("frames");
  m.truncated = need.Int("truncated") != 0;
  need.String("end", m.end);
  m.red_light_frames = need.Int("red_light_frames");
}

// The BEV's planes, height and width from the shape of dataset 'bev'.
void ReadBevShape(hid_t f, const std::string& path, EpisodeMeta& m) {
  std::vector<hsize_t> bev_shape;
  if (!DatasetShape(f, "bev", bev_shape) || bev_shape.size() != 4)
    throw DatasetError(path, "dataset 'bev' is missing or not (frames, planes, height, width)");
  m.bev_planes = static_cast<int>(bev_shape[1]);
  m.bev_height = static_cast<int>(bev_shape[2]);
  m.bev_width = static_cast<int>(bev_shape[3]);
}

// The per-frame datasets of an episode with `m`'s cameras and BEV (all but camera_jpeg).
std::vector<SeriesSpec> FrameSeries(const EpisodeMeta& m) {
  const long c = static_cast<long>(m.camera_names.size());
  return {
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
}

// Throws unless dataset `s` of `f` has `frames` rows of its documented shape.
void CheckSeriesShape(hid_t f, const std::string& path, const SeriesSpec& s, std::int64_t frames) {
  std::vector<hsize_t> shape;
  if (!DatasetShape(f, s.name, shape)) throw DatasetError(path, std::string("missing dataset '") + s.name + "'");
  bool ok = shape.size() == s.row.size() + 1 && static_cast<std::int64_t>(shape[0]) == frames;
  for (std::size_t k = 0; ok && k < s.row.size(); ++k) ok = static_cast<long>(shape[k + 1]) == s.row[k];
  if (!ok)
    throw DatasetError(path, std::string("dataset '") + s.name + "' does not have " + std::to_string(frames) +
                                 " rows of the documented shape (truncated or corrupt)");
}

// Reads all `n` rows of dataset `name` of `f` into `out` (nothing when n is 0).
void ReadAllRows(hid_t f, const std::string& path, const char* name, hid_t type, hsize_t n, void* out) {
  if (n == 0) return;
  H5Handle d(H5Dopen2(f, name, H5P_DEFAULT));
  if (!d.valid()) throw DatasetError(path, std::string("missing dataset '") + name + "'");
  ReadRows(d.get(), name, type, 0, n, out);
}

// The route's targets and waypoints from group 'route' of `f`.
void ReadRoute(hid_t f, const std::string& path, EpisodeMeta& m) {
  std::vector<hsize_t> t_shape, w_shape;
  if (!DatasetShape(f, "route/target_xy", t_shape) || t_shape.size() != 2 ||
      !DatasetShape(f, "route/waypoints", w_shape) || w_shape.size() != 2)
    throw DatasetError(path, "missing or malformed group 'route'");
  const hsize_t t = t_shape[0], w = w_shape[0];
  m.target_xy.resize(t);
  m.target_latlon.resize(t);
  m.target_s.resize(t);
  m.target_command.resize(t);
  m.waypoints.resize(w);
  try {
    ReadAllRows(f, path, "route/target_xy", H5T_NATIVE_DOUBLE, t, m.target_xy.data());
    ReadAllRows(f, path, "route/target_latlon", H5T_NATIVE_DOUBLE, t, m.target_latlon.data());
    ReadAllRows(f, path, "route/target_s", H5T_NATIVE_DOUBLE, t, m.target_s.data());
    ReadAllRows(f, path, "route/target_command", H5T_NATIVE_UINT8, t, m.target_command.data());
    ReadAllRows(f, path, "route/waypoints", H5T_NATIVE_DOUBLE, w, m.waypoints.data());
  } catch (const std::runtime_error& e) {
    throw DatasetError(path, e.what());
  }
}

}  // namespace

struct EpisodeReader::Impl {
  H5Handle file;
  std::map<std::string, H5Handle> sets;
  hid_t Get(const char* name) const { return sets.at(name).get(); }

  // Opens `path` read-only; a DatasetError when it is missing or not an HDF5 file.
  void Open(const std::string& path) {
    if (!std::filesystem::exists(path)) throw DatasetError(path, "no such file");
    if (H5Fis_hdf5(path.c_str()) <= 0) throw DatasetError(path, "not an HDF5 file (truncated or corrupt)");
    file = H5Handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
    if (!file.valid()) throw DatasetError(path, "HDF5 cannot open the file (truncated or corrupt)");
  }

  // Checks and opens every per-frame dataset of an episode with `m`'s constants.
  void OpenFrameSeries(const std::string& path, const EpisodeMeta& m) {
    const hid_t f = file.get();
    for (const SeriesSpec& s : FrameSeries(m)) {
      CheckSeriesShape(f, path, s, m.frames);
      sets.emplace(s.name, H5Handle(H5Dopen2(f, s.name, H5P_DEFAULT)));
    }
    std::vector<hsize_t> jpeg_shape;
    if (!DatasetShape(f, "camera_jpeg", jpeg_shape) || jpeg_shape.size() != 1)
      throw DatasetError(path, "missing dataset 'camera_jpeg'");
    sets.emplace("camera_jpeg", H5Handle(H5Dopen2(f, "camera_jpeg", H5P_DEFAULT)));
  }
};

EpisodeReader::EpisodeReader(std::string path) : path_(std::move(path)), impl_(std::make_unique<Impl>()) {
  SilenceHdf5Errors();
  std::lock_guard<std::recursive_mutex> lock(Hdf5Mutex());
  impl_->Open(path_);
  const hid_t f = impl_->file.get();
  meta_.format_version = static_cast<int>(CheckFormat(f, path_));
  ReadAttributes(f, path_, meta_);
  ReadBevShape(f, path_, meta_);
  impl_->OpenFrameSeries(path_, meta_);
  ReadRoute(f, path_, meta_);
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
