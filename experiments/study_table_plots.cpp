#include "experiments/study_table_plots.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "experiments/atomic_file.hpp"

namespace sd {
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

const cv::Scalar kText{40, 40, 40};
const cv::Scalar kColors[] = {{200, 80, 20},  {20, 20, 200},  {60, 160, 60},  {160, 60, 160},
                              {20, 160, 200}, {120, 120, 20}, {20, 120, 120}, {90, 90, 90}};

void Text(cv::Mat& img, const std::string& s, cv::Point p, double scale = 0.42, cv::Scalar c = kText) {
  cv::putText(img, s, p, cv::FONT_HERSHEY_SIMPLEX, scale, c, 1, cv::LINE_AA);
}

void WritePng(const std::string& path, const cv::Mat& img) {
  std::vector<uchar> buf;
  if (cv::imencode(".png", img, buf)) WriteFileAtomic(path, std::string(buf.begin(), buf.end()));
}

std::string Fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

// The paper's DS of `agent` as a number (a leading number of a text such as "0.778 ± 0.192"), or NaN.
double PaperDs(const json& study, const std::string& agent) {
  const json& p = study.value("paper", json());
  if (!p.is_object() || !p.contains(agent) || !p[agent].contains("driving_score")) return std::nan("");
  const json& v = p[agent]["driving_score"];
  if (v.is_number()) return v.get<double>();
  try {
    return std::stod(v.get<std::string>());
  } catch (const std::exception&) {
    return std::nan("");  // "< 0.05": no tick
  }
}

// DS per row: bars from 0 to the mean, error bars of ± std, the paper's value as a tick.
cv::Mat BarChart(const json& study) {
  const json& rows = study["table"]["rows"];
  const int bar = 44, left = 60, top = 40, height = 300;
  cv::Mat img(top + height + 150, std::max(420, left + bar * static_cast<int>(rows.size()) * 3 / 2 + 30), CV_8UC3,
              cv::Scalar(255, 255, 255));
  Text(img, "driving score per row (mean +- std over training seeds; black: paper)", {10, 22}, 0.5);
  auto py = [&](double v) { return top + height - static_cast<int>(height * std::clamp(v, 0.0, 1.2) / 1.2); };
  for (int k = 0; k <= 6; ++k) {
    Text(img, Fmt(0.2 * k), {10, py(0.2 * k) + 4}, 0.38);
    cv::line(img, {left, py(0.2 * k)}, {img.cols - 10, py(0.2 * k)}, {230, 230, 230}, 1);
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const int x = left + 10 + static_cast<int>(i) * bar * 3 / 2;
    const json& m = rows[i]["metrics"];
    if (m.contains("driving_score")) {
      const double mean = m["driving_score"]["mean"], sd = m["driving_score"]["std"];
      cv::rectangle(img, {x, py(mean)}, {x + bar, py(0)}, kColors[i % 8], -1);
      cv::line(img, {x + bar / 2, py(mean - sd)}, {x + bar / 2, py(mean + sd)}, {0, 0, 0}, 1, cv::LINE_AA);
      cv::line(img, {x + bar / 4, py(mean + sd)}, {x + 3 * bar / 4, py(mean + sd)}, {0, 0, 0}, 1);
      cv::line(img, {x + bar / 4, py(mean - sd)}, {x + 3 * bar / 4, py(mean - sd)}, {0, 0, 0}, 1);
    }
    if (const double p = PaperDs(study, rows[i]["agent"]); std::isfinite(p))
      cv::line(img, {x - 3, py(p)}, {x + bar + 3, py(p)}, {0, 0, 0}, 3);
    cv::Mat label(20, 150, CV_8UC3, cv::Scalar(255, 255, 255));
    Text(label, rows[i]["agent"].get<std::string>().substr(0, 22), {2, 14}, 0.38);
    cv::rotate(label, label, cv::ROTATE_90_COUNTERCLOCKWISE);
    label.copyTo(img(cv::Rect(x + bar / 2 - 10, top + height + 0, 20, 150) & cv::Rect(0, 0, img.cols, img.rows)));
  }
  return img;
}

// The training each row's curve comes from: the first cell of the row with a finished training.
std::vector<std::pair<std::string, std::string>> CurveSources(const json& study) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const json& a : study["agents"]) {
    if (a.value("train", "").empty()) continue;  // `from:` rows score another row's training
    for (const json& c : study["cells"])
      if (c["agent"] == a["name"] && c.contains("training") && c["training"]["status"] == "done") {
        out.emplace_back(a["name"], c["training"]["path"]);
        break;
      }
  }
  return out;
}

cv::Mat CurvePlot(const std::vector<std::string>& names,
                  const std::vector<std::vector<std::pair<double, double>>>& lines) {
  cv::Mat img(460, 760, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Rect area(80, 40, 640, 340);
  cv::rectangle(img, area, {200, 200, 200}, 1);
  Text(img, "learning curves: episode return vs env steps (first training seed)", {10, 22}, 0.5);
  double x1 = 1, lo = INFINITY, hi = -INFINITY;
  for (const auto& l : lines)
    for (const auto& [x, y] : l) x1 = std::max(x1, x), lo = std::min(lo, y), hi = std::max(hi, y);
  if (!(hi >= lo)) return img;
  if (hi - lo < 1e-9) lo -= 0.5, hi += 0.5;
  auto px = [&](double x, double y) {
    return cv::Point(area.x + static_cast<int>((area.width - 1) * x / x1),
                     area.y + area.height - 1 - static_cast<int>((area.height - 1) * (y - lo) / (hi - lo)));
  };
  for (int k = 0; k <= 4; ++k) Text(img, Fmt(lo + (hi - lo) * k / 4), {10, px(0, lo + (hi - lo) * k / 4).y + 4}, 0.38);
  for (int k = 0; k <= 4; ++k) Text(img, Fmt(x1 * k / 4), {px(x1 * k / 4, lo).x - 12, area.y + area.height + 18}, 0.38);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::vector<cv::Point> pts;
    for (const auto& [x, y] : lines[i]) pts.push_back(px(x, y));
    if (pts.size() >= 2) cv::polylines(img, pts, false, kColors[i % 8], 2, cv::LINE_AA);
    for (const auto& p : pts.size() == 1 ? pts : std::vector<cv::Point>()) cv::circle(img, p, 4, kColors[i % 8], -1);
    Text(img, names[i], {area.x + 10, area.y + 18 + 16 * static_cast<int>(i)}, 0.42, kColors[i % 8]);
  }
  Text(img, "env steps", {area.x + area.width / 2 - 30, img.rows - 12});
  return img;
}

}  // namespace

std::vector<std::pair<double, double>> ReadLearningCurve(const std::string& csv) {
  std::ifstream in(csv);
  std::string line, cell;
  std::vector<std::pair<double, double>> out;
  if (!std::getline(in, line)) return out;
  int xi = -1, yi = -1, i = 0;
  for (std::stringstream h(line); std::getline(h, cell, ','); ++i) {
    if (cell == "env_steps") xi = i;
    if (cell == "episode_return") yi = i;
  }
  while (xi >= 0 && yi >= 0 && std::getline(in, line)) {
    std::vector<std::string> v;
    for (std::stringstream r(line); std::getline(r, cell, ',');) v.push_back(cell);
    if (static_cast<int>(v.size()) <= std::max(xi, yi)) continue;
    try {
      const double x = std::stod(v[xi]), y = std::stod(v[yi]);
      if (std::isfinite(x) && std::isfinite(y)) out.emplace_back(x, y);
    } catch (const std::exception&) {
    }
  }
  return out;
}

std::vector<std::string> WriteStudyTablePlots(const std::string& out_dir, const json& study) {
  std::vector<std::string> names;
  if (!study.value("table", json()).is_object()) return names;
  WritePng((fs::path(out_dir) / "table_driving_score.png").string(), BarChart(study));
  names.push_back("table_driving_score.png");
  std::vector<std::string> rows;
  std::vector<std::vector<std::pair<double, double>>> lines;
  for (const auto& [agent, path] : CurveSources(study)) {
    rows.push_back(agent);
    lines.push_back(ReadLearningCurve((fs::path(out_dir) / path / "train" / "train_log.csv").string()));
  }
  if (rows.empty()) return names;
  WritePng((fs::path(out_dir) / "learning_curves.png").string(), CurvePlot(rows, lines));
  names.push_back("learning_curves.png");
  return names;
}

}  // namespace sd
