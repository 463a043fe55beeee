#include "perception/bev_lifting.hpp"

namespace sd {

Eigen::Vector2d VoxelCellCentre(const BevSpec& bev, const VoxelGrid& grid, int row, int col) {
  const double sr = static_cast<double>(bev.height) / grid.rows, sc = static_cast<double>(bev.width) / grid.cols;
  // Cell (row, col) covers BEV pixels [row*sr, (row+1)*sr); BEV pixel centres are at integers.
  const double bev_row = (row + 0.5) * sr - 0.5, bev_col = (col + 0.5) * sc - 0.5;
  const double ego_row = bev.height - bev.ego_from_bottom;
  return {(ego_row - bev_row) / bev.pixels_per_meter, (bev.ego_col - bev_col) / bev.pixels_per_meter};
}

LiftingMatrix MakeLiftingMatrix(const CameraRig& rig, const BevSpec& bev, const VoxelGrid& grid, int fw, int fh) {
  const int n = static_cast<int>(rig.cameras.size()), z_count = static_cast<int>(grid.heights_m.size());
  const int64_t cells = static_cast<int64_t>(grid.rows) * grid.cols;
  std::vector<int64_t> rows, cols;
  std::vector<float> vals;
  struct Tap {
    int64_t col;
    double w;
  };
  std::vector<Tap> taps;
  for (int z = 0; z < z_count; ++z)
    for (int r = 0; r < grid.rows; ++r)
      for (int c = 0; c < grid.cols; ++c) {
        const Eigen::Vector2d centre = VoxelCellCentre(bev, grid, r, c);
        const Eigen::Vector3d p_ego(centre.x(), centre.y(), grid.heights_m[z]);
        taps.clear();
        int seen = 0;
        for (int k = 0; k < n; ++k) {
          const CameraSpec& cam = rig.cameras[k];
          const auto uv = ProjectEgoPoint(cam, p_ego);
          if (!uv) continue;
          const Eigen::Matrix4d t = cam.CameraToEgo();
          const Eigen::Vector3d p_cam = t.block<3, 3>(0, 0).transpose() * (p_ego - t.block<3, 1>(0, 3));
          if (p_cam.z() < 0.1) continue;
          const double gx = 2.0 * uv->x() / cam.width - 1.0, gy = 2.0 * uv->y() / cam.height - 1.0;
          if (std::abs(gx) > 1.0 || std::abs(gy) > 1.0) continue;
          ++seen;
          // grid_sample's unnormalisation (align_corners = false): x = ((gx + 1) * w - 1) / 2.
          const double x = ((gx + 1.0) * fw - 1.0) / 2.0, y = ((gy + 1.0) * fh - 1.0) / 2.0;
          const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
          const double ax = x - x0, ay = y - y0;
          for (int dy = 0; dy < 2; ++dy)
            for (int dx = 0; dx < 2; ++dx) {
              const int xi = x0 + dx, yi = y0 + dy;
              const double w = (dx ? ax : 1.0 - ax) * (dy ? ay : 1.0 - ay);
              if (xi < 0 || yi < 0 || xi >= fw || yi >= fh || w <= 0) continue;  // zero padding
              taps.push_back({static_cast<int64_t>(k) * fw * fh + static_cast<int64_t>(yi) * fw + xi, w});
            }
        }
        const int64_t row = z * cells + static_cast<int64_t>(r) * grid.cols + c;
        for (const Tap& t : taps) {
          rows.push_back(row);
          cols.push_back(t.col);
          vals.push_back(static_cast<float>(t.w / seen));
        }
      }
  const int64_t nnz = static_cast<int64_t>(vals.size());
  torch::Tensor idx = torch::empty({2, nnz}, torch::kLong);
  std::copy(rows.begin(), rows.end(), idx[0].data_ptr<int64_t>());
  std::copy(cols.begin(), cols.end(), idx[1].data_ptr<int64_t>());
  torch::Tensor v = torch::from_blob(vals.data(), {nnz}, torch::kFloat).clone();
  LiftingMatrix m;
  m.weights = torch::sparse_coo_tensor(idx, v, {z_count * cells, static_cast<int64_t>(n) * fw * fh}).coalesce();
  m.cameras = n;
  m.feature_height = fh;
  m.feature_width = fw;
  m.grid = grid;
  return m;
}

torch::Tensor LiftToBev(const torch::Tensor& features, const LiftingMatrix& l) {
  const int64_t bn = features.size(0), c = features.size(1), b = bn / l.cameras;
  const int64_t hw = features.size(2) * features.size(3);
  const int64_t z_count = static_cast<int64_t>(l.grid.heights_m.size());
  // (B, cams, C, hw) -> (cams * hw, B * C)
  const torch::Tensor f =
      features.reshape({b, l.cameras, c, hw}).permute({1, 3, 0, 2}).reshape({l.cameras * hw, b * c});
  const torch::Tensor v = torch::mm(l.weights, f);  // (Z * rows * cols, B * C)
  // (Z, rows, cols, B, C) -> (B, Z, C, rows, cols)
  return v.view({z_count, l.grid.rows, l.grid.cols, b, c})
      .permute({3, 0, 4, 1, 2})
      .reshape({b, z_count * c, l.grid.rows, l.grid.cols});
}

}  // namespace sd
