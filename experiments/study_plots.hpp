// The PNGs of study.md, drawn with OpenCV as experiments/training_plot.cpp draws its curves:
// per agent a heatmap of the study's `heatmap: {x, y, metric}` over two axes (numbers in
// ascending order, or any values, e.g. programme names, in the study file's order), and for
// each `plots: [{x, metric}]` entry one line per agent of the metric against a numeric axis.
// Cells that share x (and y) but differ in other axes are averaged. Written atomically.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace sd {

// Draws the plots that `study` (a study.json) asks for into `out_dir`; their file names.
std::vector<std::string> WriteStudyPlots(const std::string& out_dir, const nlohmann::json& study);

// The mean of `metric` over the finished cells of `agent` whose point has `x` = xv (and `y` =
// yv when `y` is not empty); NaN when there is none.
double MeanMetric(const nlohmann::json& study, const std::string& agent, const std::string& metric,
                  const std::string& x, double xv, const std::string& y = "", double yv = 0);
// The same with the axis values as they are in study.json (numbers or strings).
double MeanMetric(const nlohmann::json& study, const std::string& agent, const std::string& metric,
                  const std::string& x, const nlohmann::json& xv, const std::string& y, const nlohmann::json& yv);

}  // namespace sd
