// JPEG coding of the camera images stored in the driving dataset: RGB8 rows top to bottom
// (CameraImages' layout) in, JPEG bytes out, and back. Lossy by design (the cameras are the
// bulk of the data); deterministic for the same input and quality.
#pragma once

#include <cstdint>
#include <vector>

namespace sd {

// `rgb`: height x width x 3 bytes. quality 1..100.
std::vector<std::uint8_t> EncodeJpeg(const std::uint8_t* rgb, int width, int height, int quality);
// Decodes into `rgb` (height x width x 3, RGB). False when the bytes are not a JPEG of that size.
bool DecodeJpeg(const std::vector<std::uint8_t>& jpeg, int width, int height, std::uint8_t* rgb);

}  // namespace sd
