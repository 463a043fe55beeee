#include "perception/bev_resample.hpp"

#include <cmath>
#include <stdexcept>

namespace sd {
namespace F = torch::nn::functional;

bool SameBevCoverage(const BevSpec& a, const BevSpec& b) {
  const double px = 1.0 / std::min(a.pixels_per_meter, b.pixels_per_meter) + 1e-9;  // m, one coarse pixel
  auto m = [](double v, const BevSpec& s) { return v / s.pixels_per_meter; };
  return std::abs(m(a.width, a) - m(b.width, b)) < px && std::abs(m(a.height, a) - m(b.height, b)) < px &&
         std::abs(m(a.ego_col, a) - m(b.ego_col, b)) < px && std::abs(m(a.ego_row(), a) - m(b.ego_row(), b)) < px;
}

std::string DescribeBevGeometry(const BevSpec& s) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%dx%d px at %g px/m (%g m)", s.width, s.height, s.pixels_per_meter,
                s.width / s.pixels_per_meter);
  return buf;
}

torch::Tensor DownsampleBevLabels(const torch::Tensor& labels, int factor, const std::vector<bool>& line) {
  if (factor < 1) throw std::invalid_argument("DownsampleBevLabels: factor must be >= 1");
  if (static_cast<int64_t>(line.size()) != labels.size(1))
    throw std::invalid_argument("DownsampleBevLabels: one line flag per class expected");
  if (factor == 1) return labels;
  const auto k = F::AvgPool2dFuncOptions(factor).stride(factor);
  const torch::Tensor mean = F::avg_pool2d(labels, k);  // fraction of the cell's pixels present
  std::vector<torch::Tensor> out;
  for (int64_t c = 0; c < labels.size(1); ++c) {
    const torch::Tensor m = mean.select(1, c);
    out.push_back(line[static_cast<std::size_t>(c)] ? m.gt(0.0) : m.ge(0.5 - 1e-6));
  }
  return torch::stack(out, 1).to(labels.scalar_type());
}

namespace {

// For each output index i of `n_out` px (ego at `ego_out`), the input index whose centre is
// nearest the same metric position (ego at `ego_in`), clamped to [0, n_in).
torch::Tensor NearestIndex(int n_out, double ego_out, double ppm_out, int n_in, double ego_in, double ppm_in) {
  torch::Tensor idx = torch::empty({n_out}, torch::kLong);
  int64_t* p = idx.data_ptr<int64_t>();
  for (int i = 0; i < n_out; ++i) {
    const double j = std::floor((i - ego_out) * ppm_in / ppm_out + ego_in + 0.5);
    p[i] = static_cast<int64_t>(std::clamp(j, 0.0, static_cast<double>(n_in - 1)));
  }
  return idx;
}

}  // namespace

torch::Tensor ResampleBevPlanes(const torch::Tensor& planes, const BevSpec& from, const BevSpec& to) {
  if (planes.size(2) != from.height || planes.size(3) != from.width)
    throw std::invalid_argument("ResampleBevPlanes: planes are not " + DescribeBevGeometry(from));
  if (!SameBevCoverage(from, to))
    throw std::invalid_argument("ResampleBevPlanes: " + DescribeBevGeometry(from) + " and " + DescribeBevGeometry(to) +
                                " cover different areas");
  if (from.width == to.width && from.height == to.height && from.pixels_per_meter == to.pixels_per_meter &&
      from.ego_col == to.ego_col && from.ego_row() == to.ego_row())
    return planes;
  const torch::Tensor rows =
      NearestIndex(to.height, to.ego_row(), to.pixels_per_meter, from.height, from.ego_row(), from.pixels_per_meter);
  const torch::Tensor cols =
      NearestIndex(to.width, to.ego_col, to.pixels_per_meter, from.width, from.ego_col, from.pixels_per_meter);
  return planes.index_select(2, rows.to(planes.device())).index_select(3, cols.to(planes.device()));
}

}  // namespace sd
