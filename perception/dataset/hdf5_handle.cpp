#include "perception/dataset/hdf5_handle.hpp"

#include <stdexcept>

namespace sd {

std::recursive_mutex& Hdf5Mutex() {
  static std::recursive_mutex m;
  return m;
}

void SilenceHdf5Errors() {
  static std::once_flag once;
  std::call_once(once, [] {
    std::lock_guard<std::recursive_mutex> lock(Hdf5Mutex());
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  });
}

H5Handle& H5Handle::operator=(H5Handle&& o) noexcept {
  if (this != &o) {
    Close();
    id_ = o.id_;
    o.id_ = -1;
  }
  return *this;
}

bool H5Handle::Close() {
  if (id_ < 0) return true;
  std::lock_guard<std::recursive_mutex> lock(Hdf5Mutex());
  herr_t st = 0;
  switch (H5Iget_type(id_)) {
    case H5I_FILE:
      st = H5Fclose(id_);
      break;
    case H5I_GROUP:
      st = H5Gclose(id_);
      break;
    case H5I_DATASET:
      st = H5Dclose(id_);
      break;
    case H5I_DATASPACE:
      st = H5Sclose(id_);
      break;
    case H5I_DATATYPE:
      st = H5Tclose(id_);
      break;
    case H5I_GENPROP_LST:
      st = H5Pclose(id_);
      break;
    case H5I_ATTR:
      st = H5Aclose(id_);
      break;
    default:
      st = H5Idec_ref(id_) < 0 ? -1 : 0;
      break;
  }
  id_ = -1;
  return st >= 0;
}

H5Handle NoTimesCreateProperties(hid_t class_id) {
  H5Handle p(H5Pcreate(class_id));
  H5Pset_obj_track_times(p.get(), 0);
  return p;
}

namespace {

void Check(herr_t st, const char* what, const char* name) {
  if (st < 0) throw std::runtime_error(std::string("HDF5: ") + what + " '" + name + "' failed");
}

H5Handle StringType() {
  H5Handle t(H5Tcopy(H5T_C_S1));
  H5Tset_size(t.get(), H5T_VARIABLE);
  H5Tset_cset(t.get(), H5T_CSET_UTF8);
  return t;
}

void WriteScalarAttr(hid_t obj, const char* name, hid_t type, const void* value) {
  std::lock_guard<std::recursive_mutex> lock(Hdf5Mutex());
  if (H5Aexists(obj, name) > 0) H5Adelete(obj, name);
  H5Handle space(H5Screate(H5S_SCALAR));
  H5Handle attr(H5Acreate2(obj, name, type, space.get(), H5P_DEFAULT, H5P_DEFAULT));
  if (!attr.valid()) Check(-1, "creating attribute", name);
  Check(H5Awrite(attr.get(), type, value), "writing attribute", name);
}

// Opens a scalar attribute whose stored type is of `cls`; invalid handle otherwise.
H5Handle OpenAttr(hid_t obj, const char* name, H5T_class_t cls) {
  if (H5Aexists(obj, name) <= 0) return {};
  H5Handle attr(H5Aopen(obj, name, H5P_DEFAULT));
  if (!attr.valid()) return {};
  H5Handle type(H5Aget_type(attr.get()));
  if (H5Tget_class(type.get()) != cls) return {};
  H5Handle space(H5Aget_space(attr.get()));
  if (H5Sget_simple_extent_npoints(space.get()) != 1) return {};
  return attr;
}

}  // namespace

void WriteAttr(hid_t obj, const char* name, const std::string& value) {
  std::lock_guard<std::recursive_mutex> lock(Hdf5Mutex());
  H5Handle type = StringType();
  const char* p = value.c_str();
  WriteScalarAttr(obj, name, type.get(), &p);
}

void WriteAttr(hid_t obj, const char* name, std::int64_t value) { WriteScalarAttr(obj, name, H5T_STD_I64LE, &value); }

void WriteAttr(hid_t obj, const char* name, double value) { WriteScalarAttr(obj, name, H5T_IEEE_F64LE, &value); }

bool ReadAttr(hid_t obj, const char* name, std::string& value) {
  std::lock_guard<std::recursive_mutex> lock(Hdf5Mutex());
  H5Handle attr = OpenAttr(obj, name, H5T_STRING);
  if (!attr.valid()) return false;
  H5Handle stored(H5Aget_type(attr.get()));
  if (H5Tis_variable_str(stored.get()) <= 0) return false;
  H5Handle type = StringType();
  char* p = nullptr;
  if (H5Aread(attr.get(), type.get(), &p) < 0 || !p) return false;
  value = p;
  H5free_memory(p);
  return true;
}

bool ReadAttr(hid_t obj, const char* name, std::int64_t& value) {
  std::lock_guard<std::recursive_mutex> lock(Hdf5Mutex());
  H5Handle attr = OpenAttr(obj, name, H5T_INTEGER);
  return attr.valid() && H5Aread(attr.get(), H5T_NATIVE_INT64, &value) >= 0;
}

bool ReadAttr(hid_t obj, const char* name, double& value) {
  std::lock_guard<std::recursive_mutex> lock(Hdf5Mutex());
  H5Handle attr = OpenAttr(obj, name, H5T_FLOAT);
  return attr.valid() && H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &value) >= 0;
}

void WriteDataset(hid_t parent, const char* name, hid_t mem_type, const std::vector<hsize_t>& dims, const void* data) {
  std::lock_guard<std::recursive_mutex> lock(Hdf5Mutex());
  H5Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr));
  H5Handle dcpl = NoTimesCreateProperties(H5P_DATASET_CREATE);
  H5Handle dset(H5Dcreate2(parent, name, mem_type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT));
  if (!dset.valid()) Check(-1, "creating dataset", name);
  bool empty = false;
  for (hsize_t d : dims) empty = empty || d == 0;
  if (!empty) Check(H5Dwrite(dset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "writing dataset", name);
}

}  // namespace sd
