// PoseLocalizer: a fixed-lag smoother. Each tick adds one state (x, y, yaw) warm-started by
// dead reckoning, re-solves the window with Ceres (automatic differentiation) and, once the
// window is full, marginalises its oldest state: the factors touching it (its prior, GNSS,
// compass and the motion to the next state) are linearised at the current estimate and the
// oldest state is eliminated by a Schur complement, leaving a 3x3 Gaussian prior (information
// and gradient) on the next state. So nothing is forgotten as the window slides.
#include "perception/pose_localizer.hpp"

#include <ceres/autodiff_cost_function.h>
#include <ceres/jet.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/config_error.hpp"
#include "perception/json_config.hpp"

namespace sd {

namespace {

double ScalarOf(double v) { return v; }
template <class T, int N>
double ScalarOf(const ceres::Jet<T, N>& j) {
  return j.a;
}

// a wrapped to (-pi, pi] by whole turns decided on the value (derivative exactly 1).
template <class T>
T WrapDiff(const T& a) {
  const double k = std::round(ScalarOf(a) / (2.0 * kPi));
  return a - T(2.0 * kPi * k);
}

struct GnssResidual {
  double zx, zy, weight;  // m, m, 1/m
  template <class T>
  bool operator()(const T* s, T* r) const {
    r[0] = (s[0] - T(zx)) * weight;
    r[1] = (s[1] - T(zy)) * weight;
    return true;
  }
};

struct CompassResidual {
  double heading, weight;  // rad, 1/rad
  template <class T>
  bool operator()(const T* s, T* r) const {
    r[0] = WrapDiff(s[2] - T(heading)) * weight;
    return true;
  }
};

// From state a to state b in one tick: displacement (forward, lateral) in the frame of the
// mid-tick heading a.yaw + w dt / 2, yaw change w dt. Residuals whitened along / across that
// heading and on yaw.
struct MotionResidual {
  double forward, lateral;  // m, predicted displacement in the mid-tick frame
  double turn;              // rad, w dt
  double w_along, w_cross, w_yaw;
  template <class T>
  bool operator()(const T* a, const T* b, T* r) const {
    using std::cos;
    using std::sin;
    const T heading = a[2] + T(0.5 * turn);
    const T c = cos(heading), s = sin(heading);
    const T dx = b[0] - a[0], dy = b[1] - a[1];
    r[0] = (c * dx + s * dy - T(forward)) * w_along;
    r[1] = (c * dy - s * dx - T(lateral)) * w_cross;
    r[2] = WrapDiff(b[2] - a[2] - T(turn)) * w_yaw;
    return true;
  }
};

struct PriorResidual {
  Eigen::Vector3d mean, offset;
  Eigen::Matrix3d sqrt_information;
  template <class T>
  bool operator()(const T* s, T* r) const {
    const T d[3] = {s[0] - T(mean[0]), s[1] - T(mean[1]), WrapDiff(s[2] - T(mean[2]))};
    for (int i = 0; i < 3; ++i) {
      r[i] = T(offset[i]);
      for (int j = 0; j < 3; ++j) r[i] += T(sqrt_information(i, j)) * d[j];
    }
    return true;
  }
};

// The motion model's numbers for one tick from the mean speed v (m/s) and yaw rate w (rad/s).
MotionResidual MakeMotion(const LocalizerConfig& c, double v, double w, double dt) {
  const double vy = std::clamp(c.lever_arm * w, -v, v);  // m/s sideways (kinematic side slip)
  const double vx = std::sqrt(std::max(0.0, v * v - vy * vy));
  const double s2 = c.slip_std * c.slip_std;
  const double along = dt * c.speed_std;
  const double cross_heading = v * dt * 0.5 * dt * c.gyro_std;  // heading error of the mid-tick frame
  const double cross_lever = c.lever_arm * c.gyro_std * dt;
  const double yaw = dt * c.gyro_std;
  MotionResidual m;
  m.forward = vx * dt;
  m.lateral = vy * dt;
  m.turn = w * dt;
  m.w_along = 1.0 / std::sqrt(along * along + s2);
  m.w_cross = 1.0 / std::sqrt(cross_heading * cross_heading + cross_lever * cross_lever + s2);
  m.w_yaw = 1.0 / std::sqrt(yaw * yaw + c.yaw_process_std * c.yaw_process_std);
  return m;
}

ceres::LinearSolverType SolverType(const std::string& name) {
  if (name == "dense_qr") return ceres::DENSE_QR;
  if (name == "dense_normal_cholesky") return ceres::DENSE_NORMAL_CHOLESKY;
  return ceres::SPARSE_NORMAL_CHOLESKY;
}

}  // namespace

void LocalizerConfig::Validate(const std::string& source) const {
  auto positive = [&](double v, const char* key, const char* hint) {
    if (!(v > 0) || !std::isfinite(v))
      throw ConfigError(source, key, "must be a positive number, got " + std::to_string(v), hint);
  };
  auto non_negative = [&](double v, const char* key, const char* hint) {
    if (!(v >= 0) || !std::isfinite(v)) throw ConfigError(source, key, "must be >= 0, got " + std::to_string(v), hint);
  };
  if (window < 2) throw ConfigError(source, "window", "must be >= 2 ticks, got " + std::to_string(window), "e.g. 20");
  positive(gnss_std, "gnss_std", "the GNSS position noise per axis in m, e.g. 1.0");
  positive(gyro_std, "gyro_std", "the gyroscope noise in rad/s, e.g. 0.01");
  positive(compass_std, "compass_std", "the compass noise in rad, e.g. 0.05");
  positive(speed_std, "speed_std", "the speedometer noise in m/s, e.g. 0.1");
  non_negative(slip_std, "slip_std", "unmodelled motion in m per tick, e.g. 0.02");
  non_negative(yaw_process_std, "yaw_process_std", "unmodelled yaw change in rad per tick, e.g. 0.002");
  non_negative(lever_arm, "lever_arm", "m from the non-slipping axle to the tracked point, e.g. 1.5");
  if (slip_std == 0 && speed_std == 0) throw ConfigError(source, "slip_std", "must be > 0", "e.g. 0.02");
  if (max_iterations < 1)
    throw ConfigError(source, "max_iterations", "must be >= 1, got " + std::to_string(max_iterations), "e.g. 10");
  if (linear_solver != "dense_qr" && linear_solver != "dense_normal_cholesky" &&
      linear_solver != "sparse_normal_cholesky")
    throw ConfigError(source, "linear_solver", "unknown solver `" + linear_solver + "`",
                      "one of dense_qr, dense_normal_cholesky, sparse_normal_cholesky");
}

void LocalizerConfig::Read(JsonConfig& json) {
  json.Read("window", window);
  json.Read("gnss_std", gnss_std);
  json.Read("gyro_std", gyro_std);
  json.Read("compass_std", compass_std);
  json.Read("speed_std", speed_std);
  json.Read("slip_std", slip_std);
  json.Read("yaw_process_std", yaw_process_std);
  json.Read("lever_arm", lever_arm);
  json.Read("max_iterations", max_iterations);
  json.Read("linear_solver", linear_solver);
  Validate(json.source());
}

PoseLocalizer::PoseLocalizer(LocalizerConfig config) : config_(std::move(config)) { config_.Validate(); }
PoseLocalizer::~PoseLocalizer() = default;
PoseLocalizer::PoseLocalizer(PoseLocalizer&&) noexcept = default;
PoseLocalizer& PoseLocalizer::operator=(PoseLocalizer&&) noexcept = default;

void PoseLocalizer::Reset() {
  ticks_.clear();
  prior_ = Prior{};
  last_iterations_ = 0;
  updates_ = 0;
}

Pose2 PoseLocalizer::Update(const Vec2& gnss_xy, double gyro_z, double compass, double speed, double dt) {
  if (!std::isfinite(gnss_xy.x()) || !std::isfinite(gnss_xy.y()) || !std::isfinite(gyro_z) || !std::isfinite(compass) ||
      !std::isfinite(speed))
    throw std::invalid_argument("PoseLocalizer::Update: non-finite sensor reading");
  if (initialised() && !(dt > 0 && std::isfinite(dt)))
    throw std::invalid_argument("PoseLocalizer::Update: dt must be > 0 s, got " + std::to_string(dt));
  speed = std::max(0.0, speed);

  Tick tick;
  tick.gyro = gyro_z;
  tick.speed = speed;
  tick.dt = dt;
  tick.gnss = std::make_unique<ceres::AutoDiffCostFunction<GnssResidual, 2, 3>>(
      new GnssResidual{gnss_xy.x(), gnss_xy.y(), 1.0 / config_.gnss_std});
  tick.compass = std::make_unique<ceres::AutoDiffCostFunction<CompassResidual, 1, 3>>(
      new CompassResidual{compass, 1.0 / config_.compass_std});
  ++updates_;

  if (!initialised()) {
    tick.state[0] = gnss_xy.x();
    tick.state[1] = gnss_xy.y();
    tick.state[2] = WrapAngle(compass);
    ticks_.push_back(std::move(tick));
    last_iterations_ = 0;
    return {gnss_xy.x(), gnss_xy.y(), WrapAngle(compass)};
  }

  if (static_cast<int>(ticks_.size()) >= config_.window) MarginaliseOldest();

  // Motion from the previous tick: mean of both ticks' readings; warm start by dead reckoning.
  const Tick& prev = ticks_.back();
  const double v = 0.5 * (prev.speed + speed), w = 0.5 * (prev.gyro + gyro_z);
  const MotionResidual m = MakeMotion(config_, v, w, dt);
  const double heading = prev.state[2] + 0.5 * m.turn;
  tick.state[0] = prev.state[0] + std::cos(heading) * m.forward - std::sin(heading) * m.lateral;
  tick.state[1] = prev.state[1] + std::sin(heading) * m.forward + std::cos(heading) * m.lateral;
  tick.state[2] = prev.state[2] + m.turn;
  tick.motion = std::make_unique<ceres::AutoDiffCostFunction<MotionResidual, 3, 3, 3>>(new MotionResidual(m));
  ticks_.push_back(std::move(tick));

  Solve();
  const Tick& last = ticks_.back();
  return {last.state[0], last.state[1], WrapAngle(last.state[2])};
}

void PoseLocalizer::Solve() {
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  po.disable_all_safety_checks = true;
  ceres::Problem problem(po);
  for (std::size_t i = 0; i < ticks_.size(); ++i) {
    Tick& t = ticks_[i];
    problem.AddParameterBlock(t.state, 3);
    problem.AddResidualBlock(t.gnss.get(), nullptr, t.state);
    problem.AddResidualBlock(t.compass.get(), nullptr, t.state);
    if (i > 0) problem.AddResidualBlock(t.motion.get(), nullptr, ticks_[i - 1].state, t.state);
  }
  if (prior_.active) problem.AddResidualBlock(prior_.factor.get(), nullptr, ticks_.front().state);

  ceres::Solver::Options so;
  so.linear_solver_type = SolverType(config_.linear_solver);
  so.max_num_iterations = config_.max_iterations;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  last_iterations_ = summary.num_successful_steps + summary.num_unsuccessful_steps;
}

void PoseLocalizer::MarginaliseOldest() {
  // Linearise the factors touching x0 at the current estimate: H, b over [x0, x1].
  Tick& t0 = ticks_[0];
  Tick& t1 = ticks_[1];
  Eigen::Matrix<double, 6, 6> h = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
  auto add = [&](const ceres::CostFunction& f, std::vector<double*> params, std::vector<int> columns) {
    const int m = f.num_residuals();
    std::vector<double> r(m);
    std::vector<std::vector<double>> jac(params.size(), std::vector<double>(static_cast<std::size_t>(m) * 3));
    std::vector<double*> jp;
    for (auto& j : jac) jp.push_back(j.data());
    f.Evaluate(params.data(), r.data(), jp.data());
    Eigen::MatrixXd full = Eigen::MatrixXd::Zero(m, 6);
    for (std::size_t p = 0; p < params.size(); ++p)
      full.block(0, columns[p], m, 3) =
          Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(jac[p].data(), m, 3);
    const Eigen::Map<const Eigen::VectorXd> rv(r.data(), m);
    h += full.transpose() * full;
    b += full.transpose() * rv;
  };
  add(*t0.gnss, {t0.state}, {0});
  add(*t0.compass, {t0.state}, {0});
  if (prior_.active) add(*prior_.factor, {t0.state}, {0});
  add(*t1.motion, {t0.state, t1.state}, {0, 3});

  // Schur complement: eliminate x0.
  const Eigen::Matrix3d h00 = h.topLeftCorner<3, 3>(), h01 = h.topRightCorner<3, 3>();
  const Eigen::Matrix3d h10 = h.bottomLeftCorner<3, 3>(), h11 = h.bottomRightCorner<3, 3>();
  const Eigen::Matrix3d h00_inv = h00.inverse();  // positive definite: GNSS and compass on x0
  Eigen::Matrix3d hm = h11 - h10 * h00_inv * h01;
  hm = 0.5 * (hm + hm.transpose());
  const Eigen::Vector3d bm = b.tail<3>() - h10 * h00_inv * b.head<3>();
  Eigen::LLT<Eigen::Matrix3d> llt(hm);
  Prior next;
  next.active = true;
  next.mean = Eigen::Vector3d(t1.state[0], t1.state[1], t1.state[2]);
  if (llt.info() == Eigen::Success) {
    const Eigen::Matrix3d l = llt.matrixL();
    next.sqrt_information = l.transpose();
    next.offset = l.triangularView<Eigen::Lower>().solve(bm);
  } else {  // numerically not positive definite: keep the diagonal only
    for (int i = 0; i < 3; ++i) next.sqrt_information(i, i) = std::sqrt(std::max(hm(i, i), 1e-12));
    next.offset = next.sqrt_information.diagonal().cwiseInverse().cwiseProduct(bm);
  }
  next.factor = std::make_unique<ceres::AutoDiffCostFunction<PriorResidual, 3, 3>>(
      new PriorResidual{next.mean, next.offset, next.sqrt_information});
  prior_ = std::move(next);
  t1.motion.reset();
  ticks_.pop_front();
}

}  // namespace sd
