// Camera image preprocessing shared by the camera models' training and inference: RGB8 images
// (N, H, W, 3) -> float (N, 3, out_h, out_w), resized (bilinear, antialiased) and normalised to
// about zero mean and unit spread, optionally with photometric jitter (brightness, contrast,
// saturation per image, drawn from the given generator) for training.
#pragma once

#include <torch/torch.h>

#include <random>

namespace sd {

struct PhotometricJitter {
  double brightness = 0.3;  // multiplicative, uniform in [1 - b, 1 + b]
  double contrast = 0.3;
  double saturation = 0.3;
};

// rgb: uint8 (N, H, W, 3) on the CPU. `jitter` null: no augmentation.
torch::Tensor PreprocessImages(const torch::Tensor& rgb, int out_width, int out_height, torch::Device device,
                               const PhotometricJitter* jitter = nullptr, std::mt19937_64* rng = nullptr);

}  // namespace sd
