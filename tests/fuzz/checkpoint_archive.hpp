// WriteMetaArchive: a LibTorch archive holding only a "meta" string, as sumodrive's
// checkpoints store their JSON record. The checkpoint fuzz targets put the fuzz input there
// (the archive's zip container is LibTorch's, not ours), so the metadata parser sees it.
#pragma once

#include <torch/torch.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace sd::fuzz {

inline void WriteMetaArchive(const std::string& path, const std::uint8_t* data, std::size_t size) {
  torch::serialize::OutputArchive archive;
  archive.write("meta", c10::IValue(std::string(reinterpret_cast<const char*>(data), size)));
  archive.save_to(path);
}

}  // namespace sd::fuzz
