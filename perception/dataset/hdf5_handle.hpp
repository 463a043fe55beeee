// Small RAII and helper layer over HDF5's C API for the dataset files: an owned id that
// closes itself, attributes (vlen UTF-8 strings, int64, double), and the one mutex that
// serialises every HDF5 call of the process (Debian's serial libhdf5 is not thread-safe and
// the batch loader reads on a background thread).
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

namespace sd {

// Held around every HDF5 call (reader, writer, loader thread).
std::recursive_mutex& Hdf5Mutex();
// Turns off HDF5's automatic error printing once (errors come back as return codes).
void SilenceHdf5Errors();

class H5Handle {
 public:
  H5Handle() = default;
  explicit H5Handle(hid_t id) : id_(id) {}
  H5Handle(const H5Handle&) = delete;
  H5Handle& operator=(const H5Handle&) = delete;
  H5Handle(H5Handle&& o) noexcept : id_(o.id_) { o.id_ = -1; }
  H5Handle& operator=(H5Handle&& o) noexcept;
  ~H5Handle() { Close(); }
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  // Closes by the id's kind (file, group, dataset, dataspace, type, property list, attribute).
  // Returns false when HDF5 reports an error (e.g. a failed flush of a file).
  bool Close();

 private:
  hid_t id_ = -1;
};

// Object-creation property list without modification times, so files are bit-reproducible.
H5Handle NoTimesCreateProperties(hid_t class_id);

// Attributes on a file, group or dataset. Writers throw std::runtime_error on failure;
// readers return false when the attribute is absent or of another type.
void WriteAttr(hid_t obj, const char* name, const std::string& value);
void WriteAttr(hid_t obj, const char* name, std::int64_t value);
void WriteAttr(hid_t obj, const char* name, double value);
bool ReadAttr(hid_t obj, const char* name, std::string& value);
bool ReadAttr(hid_t obj, const char* name, std::int64_t& value);
bool ReadAttr(hid_t obj, const char* name, double& value);

// A fixed-size dataset written at once (contiguous, no times). `dims` is the full shape.
void WriteDataset(hid_t parent, const char* name, hid_t mem_type, const std::vector<hsize_t>& dims, const void* data);

}  // namespace sd
