// H5Series: one per-frame dataset of an episode file, growing along its first axis as frames
// are appended: chunked (`chunk_rows` rows per chunk), deflate-compressed at `deflate_level`
// (0 = none), with a Fletcher-32 checksum per chunk so corruption is detected on read. Rows
// are buffered and written a chunk at a time. ReadRows reads rows of such a dataset back.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "perception/dataset/hdf5_handle.hpp"

namespace sd {

class H5Series {
 public:
  // `row_shape`: the shape of one row (empty for scalars); `type`: a native HDF5 type.
  H5Series(hid_t parent, const std::string& name, hid_t type, std::vector<hsize_t> row_shape, hsize_t chunk_rows,
           int deflate_level);
  // Appends `n` rows from `rows` (n * row bytes).
  void Append(const void* rows, hsize_t n = 1);
  // Writes the buffered rows (also done by Close).
  void Flush();
  void Close();
  hsize_t rows() const { return rows_ + buffered_; }

 private:
  std::string name_;
  H5Handle dset_;
  hid_t type_;
  std::vector<hsize_t> row_shape_;
  std::size_t row_bytes_ = 0;
  hsize_t chunk_rows_ = 1, rows_ = 0, buffered_ = 0;
  std::vector<std::uint8_t> buffer_;
};

// Reads rows [first, first + n) of a dataset into `out` as `type`. Throws std::runtime_error
// (naming the dataset) when it is missing, too short or unreadable (checksum, deflate).
void ReadRows(hid_t dset, const char* name, hid_t type, hsize_t first, hsize_t n, void* out);
// First-axis length and full shape of a dataset; false when it cannot be opened.
bool DatasetShape(hid_t parent, const char* name, std::vector<hsize_t>& shape);

}  // namespace sd
