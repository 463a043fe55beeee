#include "perception/dataset/hdf5_series.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace sd {

H5Series::H5Series(hid_t parent, const std::string& name, hid_t type, std::vector<hsize_t> row_shape,
                   hsize_t chunk_rows, int deflate_level)
    : name_(name), type_(type), row_shape_(std::move(row_shape)), chunk_rows_(chunk_rows < 1 ? 1 : chunk_rows) {
  std::lock_guard<std::recursive_mutex> lock(Hdf5Mutex());
  std::vector<hsize_t> dims = {0}, maxdims = {H5S_UNLIMITED}, chunk = {chunk_rows_};
  row_bytes_ = H5Tget_size(type_);
  for (hsize_t d : row_shape_) {
    dims.push_back(d);
    maxdims.push_back(d);
    chunk.push_back(d);
    row_bytes_ *= d;
  }
  H5Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), maxdims.data()));
  H5Handle dcpl = NoTimesCreateProperties(H5P_DATASET_CREATE);
  H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data());
  H5Pset_fletcher32(dcpl.get());
  if (deflate_level > 0) H5Pset_deflate(dcpl.get(), static_cast<unsigned>(deflate_level));
  dset_ = H5Handle(H5Dcreate2(parent, name.c_str(), type_, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT));
  if (!dset_.valid()) throw std::runtime_error("HDF5: creating dataset '" + name + "' failed");
  buffer_.resize(row_bytes_ * chunk_rows_);
}

void H5Series::Append(const void* rows, hsize_t n) {
  const auto* p = static_cast<const std::uint8_t*>(rows);
  while (n > 0) {
    const hsize_t take = std::min(n, chunk_rows_ - buffered_);
    std::memcpy(buffer_.data() + buffered_ * row_bytes_, p, take * row_bytes_);
    buffered_ += take;
    p += take * row_bytes_;
    n -= take;
    if (buffered_ == chunk_rows_) Flush();
  }
}

void H5Series::Flush() {
  if (buffered_ == 0 || !dset_.valid()) return;
  std::lock_guard<std::recursive_mutex> lock(Hdf5Mutex());
  std::vector<hsize_t> dims = {rows_ + buffered_}, start = {rows_}, count = {buffered_};
  for (hsize_t d : row_shape_) {
    dims.push_back(d);
    start.push_back(0);
    count.push_back(d);
  }
  bool ok = H5Dset_extent(dset_.get(), dims.data()) >= 0;
  H5Handle file_space(H5Dget_space(dset_.get()));
  ok = ok && H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr) >= 0;
  H5Handle mem_space(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr));
  ok = ok && H5Dwrite(dset_.get(), type_, mem_space.get(), file_space.get(), H5P_DEFAULT, buffer_.data()) >= 0;
  if (!ok) throw std::runtime_error("HDF5: appending to dataset '" + name_ + "' failed (disk full?)");
  rows_ += buffered_;
  buffered_ = 0;
}

void H5Series::Close() {
  Flush();
  dset_.Close();
}

void ReadRows(hid_t dset, const char* name, hid_t type, hsize_t first, hsize_t n, void* out) {
  std::lock_guard<std::recursive_mutex> lock(Hdf5Mutex());
  H5Handle file_space(H5Dget_space(dset));
  const int rank = H5Sget_simple_extent_ndims(file_space.get());
  if (rank < 1) throw std::runtime_error(std::string("dataset '") + name + "' cannot be read");
  std::vector<hsize_t> dims(rank), start(rank, 0), count(rank);
  H5Sget_simple_extent_dims(file_space.get(), dims.data(), nullptr);
  if (first + n > dims[0])
    throw std::runtime_error(std::string("dataset '") + name + "' has " + std::to_string(dims[0]) + " rows, row " +
                             std::to_string(first + n - 1) + " requested");
  start[0] = first;
  count = dims;
  count[0] = n;
  H5Handle mem_space(H5Screate_simple(rank, count.data(), nullptr));
  if (H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr) < 0 ||
      H5Dread(dset, type, mem_space.get(), file_space.get(), H5P_DEFAULT, out) < 0)
    throw std::runtime_error(std::string("dataset '") + name + "': rows " + std::to_string(first) + ".." +
                             std::to_string(first + n - 1) + " are unreadable (checksum or compression error)");
}

bool DatasetShape(hid_t parent, const char* name, std::vector<hsize_t>& shape) {
  std::lock_guard<std::recursive_mutex> lock(Hdf5Mutex());
  if (H5Lexists(parent, name, H5P_DEFAULT) <= 0) return false;
  H5Handle dset(H5Dopen2(parent, name, H5P_DEFAULT));
  if (!dset.valid()) return false;
  H5Handle space(H5Dget_space(dset.get()));
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) return false;
  shape.resize(rank);
  H5Sget_simple_extent_dims(space.get(), shape.data(), nullptr);
  return true;
}

}  // namespace sd
