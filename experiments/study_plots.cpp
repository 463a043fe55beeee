#include "experiments/study_plots.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "experiments/atomic_file.hpp"
#include "experiments/study_grid.hpp"

namespace sd {
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

const cv::Scalar kText{40, 40, 40};

// An axis's values: ascending when all are numbers, else in the file's order (heatmaps).
std::vector<json> AxisLevels(const json& study, const std::string& key) {
  std::vector<json> v;
  for (const json& a : study["axes"])
    if (a["key"] == key) v.assign(a["values"].begin(), a["values"].end());
  if (std::all_of(v.begin(), v.end(), [](const json& x) { return x.is_number(); }))
    std::sort(v.begin(), v.end(), [](const json& a, const json& b) { return a.get<double>() < b.get<double>(); });
  return v;
}

// A numeric axis's values, ascending (line plots; the study file checks the axis is numeric).
std::vector<double> AxisValues(const json& study, const std::string& key) {
  std::vector<double> v;
  for (const json& x : AxisLevels(study, key)) v.push_back(x.is_number() ? x.get<double>() : std::nan(""));
  return v;
}

std::string Fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

std::string Label(const json& v) {
  return v.is_number() ? Fmt(v.get<double>()) : v.is_string() ? v.get<std::string>() : v.dump();
}

void Text(cv::Mat& img, const std::string& s, cv::Point p, double scale = 0.45) {
  cv::putText(img, s, p, cv::FONT_HERSHEY_SIMPLEX, scale, kText, 1, cv::LINE_AA);
}

void WritePng(const std::string& path, const cv::Mat& img) {
  std::vector<uchar> buf;
  if (cv::imencode(".png", img, buf)) WriteFileAtomic(path, std::string(buf.begin(), buf.end()));
}

// One agent's heatmap: a coloured (viridis) square per (x, y) with its value written in it.
cv::Mat Heatmap(const json& study, const std::string& agent, const json& h) {
  const std::string x = h["x"], y = h["y"], metric = h["metric"];
  const std::vector<json> xs = AxisLevels(study, x), ys = AxisLevels(study, y);
  const int cell = 90, left = 110, top = 50;
  cv::Mat img(top + cell * static_cast<int>(ys.size()) + 60,
              std::max(380, left + cell * static_cast<int>(xs.size()) + 20), CV_8UC3, cv::Scalar(255, 255, 255));
  Text(img, agent + ": " + metric, {10, 22}, 0.55);
  std::vector<double> vals;
  for (const json& yv : ys)
    for (const json& xv : xs) vals.push_back(MeanMetric(study, agent, metric, x, xv, y, yv));
  double lo = INFINITY, hi = -INFINITY;
  for (double v : vals)
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  for (std::size_t j = 0; j < ys.size(); ++j) {
    const int row = static_cast<int>(ys.size() - 1 - j);  // y grows upwards
    Text(img, Label(ys[j]), {10, top + row * cell + cell / 2});
    for (std::size_t i = 0; i < xs.size(); ++i) {
      const double v = vals[j * xs.size() + i];
      const cv::Rect r(left + static_cast<int>(i) * cell, top + row * cell, cell - 2, cell - 2);
      cv::Mat level(1, 1, CV_8UC1, cv::Scalar(hi > lo ? 255.0 * (v - lo) / (hi - lo) : 128.0));
      cv::Mat rgb;
      cv::applyColorMap(level, rgb, cv::COLORMAP_VIRIDIS);
      const cv::Vec3b c = rgb.at<cv::Vec3b>(0, 0);
      cv::rectangle(img, r, std::isfinite(v) ? cv::Scalar(c[0], c[1], c[2]) : cv::Scalar(220, 220, 220), -1);
      cv::putText(img, std::isfinite(v) ? Fmt(v) : "-", {r.x + 20, r.y + cell / 2}, cv::FONT_HERSHEY_SIMPLEX, 0.5,
                  {255, 255, 255}, 1, cv::LINE_AA);
    }
  }
  for (std::size_t i = 0; i < xs.size(); ++i)
    Text(img, Label(xs[i]),
         {left + static_cast<int>(i) * cell + cell / 4, top + cell * static_cast<int>(ys.size()) + 20});
  Text(img, "x: " + x + "   y: " + y, {10, img.rows - 12});
  return img;
}

// Whether some cell of `agent` has both axes `x` and `y` in its point.
bool HasPointsOn(const json& study, const json& agent, const std::string& x, const std::string& y) {
  for (const json& c : study["cells"])
    if (c["agent"] == agent && c["point"].contains(x) && c["point"].contains(y)) return true;
  return false;
}

// The metric against x, one line per agent, with the value axis spanning the data.
cv::Mat LinePlot(const json& study, const std::string& x, const std::string& metric) {
  const std::vector<double> xs = AxisValues(study, x);
  cv::Mat img(420, 700, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Rect area(80, 40, 580, 320);
  cv::rectangle(img, area, {200, 200, 200}, 1);
  Text(img, metric + " vs " + x, {10, 22}, 0.55);
  std::vector<std::vector<double>> lines;
  double lo = INFINITY, hi = -INFINITY;
  for (const json& a : study["agents"]) {
    lines.emplace_back();
    for (double xv : xs) lines.back().push_back(MeanMetric(study, a["name"], metric, x, xv));
    for (double v : lines.back())
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  if (!(hi >= lo) || xs.empty()) return img;
  if (hi - lo < 1e-9) lo -= 0.5, hi += 0.5;
  const double x0 = xs.front(), x1 = xs.back() > xs.front() ? xs.back() : xs.front() + 1;
  auto px = [&](double xv, double yv) {
    return cv::Point(area.x + static_cast<int>((area.width - 1) * (xv - x0) / (x1 - x0)),
                     area.y + area.height - 1 - static_cast<int>((area.height - 1) * (yv - lo) / (hi - lo)));
  };
  for (int k = 0; k <= 4; ++k) Text(img, Fmt(lo + (hi - lo) * k / 4), {10, px(x0, lo + (hi - lo) * k / 4).y + 4}, 0.4);
  for (double xv : xs) Text(img, Fmt(xv), {px(xv, lo).x - 10, area.y + area.height + 18}, 0.4);
  const cv::Scalar colors[] = {{200, 80, 20}, {20, 20, 200}, {60, 160, 60}, {160, 60, 160}, {20, 160, 200}};
  for (std::size_t a = 0; a < lines.size(); ++a) {
    const cv::Scalar color = colors[a % 5];
    std::vector<cv::Point> pts;
    for (std::size_t i = 0; i < xs.size(); ++i)
      if (std::isfinite(lines[a][i])) pts.push_back(px(xs[i], lines[a][i]));
    if (pts.empty()) continue;  // an agent of another grid
    if (pts.size() >= 2) cv::polylines(img, pts, false, color, 2, cv::LINE_AA);
    for (const auto& p : pts) cv::circle(img, p, 4, color, -1);
    cv::putText(img, study["agents"][a]["name"].get<std::string>(),
                {area.x + 10, area.y + 18 + 18 * static_cast<int>(a)}, cv::FONT_HERSHEY_SIMPLEX, 0.45, color, 1,
                cv::LINE_AA);
  }
  Text(img, x, {area.x + area.width / 2 - 40, img.rows - 12});
  return img;
}

}  // namespace

double MeanMetric(const json& study, const std::string& agent, const std::string& metric, const std::string& x,
                  double xv, const std::string& y, double yv) {
  return MeanMetric(study, agent, metric, x, json(xv), y, y.empty() ? json() : json(yv));
}

double MeanMetric(const json& study, const std::string& agent, const std::string& metric, const std::string& x,
                  const json& xv, const std::string& y, const json& yv) {
  double sum = 0;
  int n = 0;
  auto at = [](const json& point, const std::string& key, const json& v) {
    if (!point.contains(key)) return false;
    if (v.is_number()) return point[key].is_number() && std::abs(point[key].get<double>() - v.get<double>()) < 1e-12;
    return point[key] == v;
  };
  for (const json& c : study["cells"]) {
    if (c["agent"] != agent || !c["metrics"].contains(metric) || !at(c["point"], x, xv)) continue;
    if (!y.empty() && !at(c["point"], y, yv)) continue;
    sum += c["metrics"][metric].get<double>();
    ++n;
  }
  return n ? sum / n : std::nan("");
}

std::vector<std::string> WriteStudyPlots(const std::string& out_dir, const json& study) {
  std::vector<std::string> names;
  if (study["heatmap"].is_object()) {
    for (const json& a : study["agents"]) {
      if (!HasPointsOn(study, a["name"], study["heatmap"]["x"], study["heatmap"]["y"])) continue;  // another grid
      const std::string name = SanitizeName("heatmap_" + a["name"].get<std::string>() + ".png");
      WritePng((fs::path(out_dir) / name).string(), Heatmap(study, a["name"], study["heatmap"]));
      names.push_back(name);
    }
  }
  for (const json& p : study["plots"]) {
    const std::string x = p["x"], metric = p["metric"];
    const std::string name = SanitizeName("plot_" + metric + "_vs_" + x.substr(x.rfind('.') + 1) + ".png");
    WritePng((fs::path(out_dir) / name).string(), LinePlot(study, x, metric));
    names.push_back(name);
  }
  return names;
}

}  // namespace sd
