#include "experiments/training_plot.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <vector>

namespace sd {
namespace fs = std::filesystem;

namespace {

// Columns of a CSV by header name.
std::map<std::string, std::vector<double>> ReadCsv(const std::string& path) {
  std::map<std::string, std::vector<double>> cols;
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> names;
  if (!std::getline(in, line)) return cols;
  std::stringstream hs(line);
  for (std::string n; std::getline(hs, n, ',');) names.push_back(n);
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::string v;
    for (std::size_t k = 0; k < names.size() && std::getline(ls, v, ','); ++k) {
      try {
        cols[names[k]].push_back(std::stod(v));
      } catch (const std::exception&) {
        cols[names[k]].push_back(std::nan(""));
      }
    }
  }
  return cols;
}

struct Series {
  std::vector<double> x, y;
  cv::Scalar color;
  std::string label;
};

void Panel(cv::Mat& img, cv::Rect area, const std::vector<Series>& series, const std::string& title, double y_min,
           double y_max, double x_max) {
  cv::rectangle(img, area, {200, 200, 200}, 1);
  cv::putText(img, title, {area.x + 6, area.y + 18}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {40, 40, 40}, 1, cv::LINE_AA);
  if (!(y_max > y_min) || !(x_max > 0)) return;
  auto px = [&](double x, double y) {
    return cv::Point(area.x + static_cast<int>((area.width - 1) * x / x_max),
                     area.y + area.height - 1 - static_cast<int>((area.height - 30) * (y - y_min) / (y_max - y_min)));
  };
  for (int k = 0; k <= 4; ++k) {
    const double y = y_min + (y_max - y_min) * k / 4;
    char b[32];
    std::snprintf(b, sizeof(b), "%.3g", y);
    cv::putText(img, b, {area.x - 52, px(0, y).y + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4, {80, 80, 80}, 1, cv::LINE_AA);
    cv::line(img, px(0, y), px(x_max, y), {235, 235, 235}, 1);
  }
  int ly = area.y + 36;
  for (const Series& s : series) {
    std::vector<cv::Point> pts;
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
      if (std::isfinite(s.y[i])) pts.push_back(px(s.x[i], std::clamp(s.y[i], y_min, y_max)));
    if (pts.size() >= 2) cv::polylines(img, pts, false, s.color, 2, cv::LINE_AA);
    for (const auto& p : pts)
      if (pts.size() < 2) cv::circle(img, p, 3, s.color, -1);
    cv::putText(img, s.label, {area.x + area.width - 200, ly}, cv::FONT_HERSHEY_SIMPLEX, 0.45, s.color, 1, cv::LINE_AA);
    ly += 18;
  }
}

}  // namespace

void PlotTrainingCurves(const std::string& run_dir) {
  auto train = ReadCsv((fs::path(run_dir) / "train_log.csv").string());
  auto eval = ReadCsv((fs::path(run_dir) / "eval_log.csv").string());
  if (train["env_steps"].empty()) return;
  const double x_max = train["env_steps"].back() / 1e6;
  auto scaled = [](std::vector<double> v) {
    for (double& x : v) x /= 1e6;
    return v;
  };
  cv::Mat img(620, 900, CV_8UC3, cv::Scalar(255, 255, 255));
  const std::vector<double>& ret = train["episode_return"];
  double lo = 0, hi = 1;
  for (double r : ret)
    if (std::isfinite(r)) lo = std::min(lo, r), hi = std::max(hi, r);
  Panel(img, {70, 10, 810, 280}, {{scaled(train["env_steps"]), ret, {200, 80, 20}, "episode return (last 100)"}},
        "training: mean episode return vs env steps (M)", lo, hi * 1.05, x_max);
  std::vector<Series> s2 = {{scaled(train["env_steps"]), train["route_completion"], {60, 160, 60}, "train RC"}};
  if (!eval["env_steps"].empty()) {
    s2.push_back({scaled(eval["env_steps"]), eval["driving_score"], {20, 20, 200}, "eval DS"});
    s2.push_back({scaled(eval["env_steps"]), eval["route_completion"], {160, 60, 160}, "eval RC"});
  }
  Panel(img, {70, 310, 810, 280}, s2, "route completion and evaluation driving score vs env steps (M)", 0, 1.0, x_max);
  const std::string out = (fs::path(run_dir) / "learning_curve.png").string();
  const std::string tmp = (fs::path(run_dir) / "learning_curve.tmp.png").string();
  if (cv::imwrite(tmp, img)) fs::rename(tmp, out);
}

}  // namespace sd
