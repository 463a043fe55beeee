// The learning curve of a training run as a PNG (OpenCV drawing; no plotting library is
// packaged): episode return and route completion over env steps from train_log.csv, and
// evaluation driving score from eval_log.csv. Written atomically to RUN/learning_curve.png.
#pragma once

#include <string>

namespace sd {

void PlotTrainingCurves(const std::string& run_dir);

}  // namespace sd
