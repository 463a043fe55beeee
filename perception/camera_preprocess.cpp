#include "perception/camera_preprocess.hpp"

namespace sd {
namespace F = torch::nn::functional;

torch::Tensor PreprocessImages(const torch::Tensor& rgb, int out_width, int out_height, torch::Device device,
                               const PhotometricJitter* jitter, std::mt19937_64* rng) {
  torch::Tensor x = rgb.to(device).permute({0, 3, 1, 2}).to(torch::kFloat).div_(255.0);
  if (x.size(2) != out_height || x.size(3) != out_width)
    x = F::interpolate(x, F::InterpolateFuncOptions()
                              .size(std::vector<int64_t>{out_height, out_width})
                              .mode(torch::kBilinear)
                              .align_corners(false)
                              .antialias(true));
  if (jitter && rng) {
    const int64_t n = x.size(0);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<float> b(n), c(n), s(n);
    for (int64_t i = 0; i < n; ++i) {
      b[i] = static_cast<float>(1.0 + jitter->brightness * u(*rng));
      c[i] = static_cast<float>(1.0 + jitter->contrast * u(*rng));
      s[i] = static_cast<float>(1.0 + jitter->saturation * u(*rng));
    }
    auto col = [&](std::vector<float>& v) { return torch::from_blob(v.data(), {n, 1, 1, 1}).clone().to(device); };
    const torch::Tensor tb = col(b), tc = col(c), ts = col(s);
    const torch::Tensor grey = x.mean(1, true);
    x = grey + (x - grey) * ts;  // saturation
    const torch::Tensor mean = x.mean({1, 2, 3}, true);
    x = ((x - mean) * tc + mean) * tb;  // contrast, brightness
    x = x.clamp(0.0, 1.0);
  }
  return (x - 0.45) / 0.25;
}

}  // namespace sd
