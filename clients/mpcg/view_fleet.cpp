#include "view_fleet.hpp"

#include <chrono>
#include <cmath>

#include "mpcg/checks/message_checks.hpp"
#include "mpcg/ros2/profile.hpp"

namespace mpcg::cli::view {

namespace {

constexpr std::size_t kRecentNavs = 32;        // a reference answers a NavState this recent
constexpr double kArcStep = 5.0 * M_PI / 180;  // rad between drawn points of an arc
// Per event, over the fleet: a client that fell this far behind (a new or a
// stalled tab) gets each vehicle's newest.
constexpr std::size_t kMaxEventSamples = 4096;

double now_ms() {
  using namespace std::chrono;
  return duration<double, std::milli>(system_clock::now().time_since_epoch()).count();
}

nlohmann::json points_json(const Polyline& points) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& p : points) out.push_back({p[0], p[1]});
  return out;
}

nlohmann::json estimate_json(const std::optional<msg::CurrentEstimate>& e) {
  if (!e) return nullptr;
  return {{"nu_x", e->nu_x},       {"nu_y", e->nu_y},   {"sigma_x", e->sigma_x},
          {"sigma_y", e->sigma_y}, {"valid", e->valid}, {"samples", e->samples}};
}

// The predicted horizon in x/y: the same integration the ROS 2 profile
// publishes as mpc/predicted_path (one function, so the two never differ).
nlohmann::json prediction_json(const VehicleState& v) {
  if (v.published_prediction) return points_json(*v.published_prediction);
  nlohmann::json out = nlohmann::json::array();
  if (!v.reference || !v.answered) return out;
  const double cx = v.estimate ? v.estimate->nu_x : 0.0;
  const double cy = v.estimate ? v.estimate->nu_y : 0.0;
  for (const auto& pose : ros2::predicted_path(*v.reference, *v.answered, cx, cy).poses) {
    out.push_back({pose.pose.position.x, pose.pose.position.y});
  }
  return out;
}

nlohmann::json sample_json(const Sample& s) {
  return {{"n", s.n},
          {"t", s.t},
          {"x", s.x},
          {"y", s.y},
          {"psi", s.psi},
          {"r", s.r},
          {"d", s.d},
          {"beta", s.beta},
          {"r_ref", s.r_ref},
          {"solve_ms", s.solve_ms},
          {"line", s.line},
          {"iterations", s.iterations},
          {"received_ms", s.received_ms}};
}

// Null rather than 0 while no Status came: "no misses" is not known yet.
nlohmann::json counter(const std::optional<msg::Status>& s, std::uint64_t msg::Status::*field) {
  return s ? nlohmann::json((*s).*field) : nlohmann::json();
}

}  // namespace

std::vector<Polyline> sample_path(const path::Path& path) {
  std::vector<Polyline> out;
  for (const std::vector<path::Point>& points : path::polylines(path, kArcStep)) {
    Polyline line;
    for (const path::Point& p : points) line.push_back({p.x, p.y});
    out.push_back(std::move(line));
  }
  return out;
}

void add_path_json(const std::vector<Polyline>& segments, nlohmann::json& out) {
  nlohmann::json flat = nlohmann::json::array();
  nlohmann::json each = nlohmann::json::array();
  for (const Polyline& segment : segments) {
    for (const auto& p : segment) flat.push_back({p[0], p[1]});
    each.push_back(points_json(segment));
  }
  out["path"] = std::move(flat);
  out["segments"] = std::move(each);
}

void Fleet::on_nav(const msg::NavState& nav) {
  std::lock_guard<std::mutex> lock(mutex_);
  vehicles_[nav.vehicle_id].nav = nav;
  auto& recent = recent_navs_[nav.vehicle_id];
  recent.push_back(nav);
  if (recent.size() > kRecentNavs) recent.pop_front();
}

void Fleet::on_reference(const msg::YawRateReference& ref) {
  std::lock_guard<std::mutex> lock(mutex_);
  VehicleState& v = vehicles_[ref.vehicle_id];
  // The pose the reference answers, else the latest (a NavState lost on the way).
  std::optional<msg::NavState> pose = v.nav;
  for (const msg::NavState& nav : recent_navs_[ref.vehicle_id]) {
    if (nav.seq == ref.seq) pose = nav;
  }
  v.reference = ref;
  v.answered = pose;
  Sample s;
  s.n = ++n_;
  s.received_ms = now_ms();
  s.t = ref.stamp.seconds();
  if (pose) {
    s.x = pose->x, s.y = pose->y, s.psi = pose->psi, s.r = pose->r;
  }
  s.d = ref.d, s.beta = ref.beta, s.r_ref = ref.r_ref, s.solve_ms = ref.solve_time * 1e3;
  s.line = ref.active_line, s.iterations = ref.iterations;
  v.history.push_back(s);
  if (v.history.size() > kHistory) v.history.pop_front();
  changed();
}

void Fleet::on_status(const msg::Status& status) {
  if (status.process != "guidance_server" || status.vehicle_id.empty()) return;
  std::lock_guard<std::mutex> lock(mutex_);
  vehicles_[status.vehicle_id].status = status;
}

void Fleet::on_estimate(const msg::CurrentEstimate& estimate) {
  std::lock_guard<std::mutex> lock(mutex_);
  vehicles_[estimate.vehicle_id].estimate = estimate;
}

void Fleet::on_mission(const msg::Mission& mission) {
  std::vector<Polyline> segments;
  try {
    segments = sample_path(checks::mission_path(mission));
  } catch (const std::exception&) {
    return;  // the guidance refuses it too (and says so in its Status)
  }
  std::lock_guard<std::mutex> lock(mutex_);
  VehicleState& v = vehicles_[mission.vehicle_id];
  v.segments = std::move(segments);
  v.mission_id = mission.mission_id;
  v.law = guidance::to_string(mission.guidance_law);
  v.path_rev = ++path_revs_;
  changed();
}

void Fleet::on_config(const msg::GuidanceConfig& config) {
  std::lock_guard<std::mutex> lock(mutex_);
  vehicles_[config.vehicle_id].r_max = config.r_max;
}

void Fleet::on_prediction(const std::string& vehicle_id, Polyline points) {
  std::lock_guard<std::mutex> lock(mutex_);
  vehicles_[vehicle_id].published_prediction = std::move(points);
}

void Fleet::changed() {
  cv_.notify_all();
}

void Fleet::wake_all() const {
  cv_.notify_all();
}

nlohmann::json Fleet::vehicle_json(const std::string& id, const VehicleState& v,
                                   const std::deque<Sample>& samples, bool with_path) const {
  nlohmann::json out = {{"id", id},
                        {"r_max", v.r_max},
                        {"mission_id", v.mission_id},
                        {"law", v.law},
                        {"path_rev", v.path_rev}};
  if (!v.history.empty()) {
    const Sample& s = v.history.back();
    out.update(sample_json(s));
  }
  const auto& ref = v.reference;
  out["status"] = ref ? msg::to_string(ref->solver_status) : "none";
  out["complete"] = ref ? ref->mission_complete : false;
  out["prediction"] = prediction_json(v);
  out["deadline_misses"] = counter(v.status, &msg::Status::deadline_misses);
  out["rejected"] = counter(v.status, &msg::Status::rejected_messages);
  out["solver_failures"] = counter(v.status, &msg::Status::solver_failures);
  out["current_estimate"] = estimate_json(v.estimate);
  nlohmann::json history = nlohmann::json::array();
  for (const Sample& s : samples) history.push_back(sample_json(s));
  out["samples"] = std::move(history);
  if (with_path) add_path_json(v.segments, out);
  return out;
}

nlohmann::json Fleet::state() const {
  std::lock_guard<std::mutex> lock(mutex_);
  nlohmann::json vehicles = nlohmann::json::array();
  for (const auto& [id, v] : vehicles_) {
    nlohmann::json one = vehicle_json(id, v, {}, true);
    nlohmann::json trail = nlohmann::json::array();
    for (const Sample& s : v.history) trail.push_back({s.x, s.y});
    one["trail"] = std::move(trail);
    vehicles.push_back(std::move(one));
  }
  return {{"vehicles", std::move(vehicles)}};
}

nlohmann::json Fleet::next_event(Cursor& cursor, int wait_ms) const {
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait_for(lock, std::chrono::milliseconds(wait_ms), [&] { return n_ > cursor.n; });
  if (n_ <= cursor.n) return nullptr;
  nlohmann::json vehicles = nlohmann::json::array();
  std::uint64_t newest = cursor.n;
  // Shared evenly, so that every vehicle of a big fleet gets its newest.
  const std::size_t budget = std::max<std::size_t>(1, kMaxEventSamples / vehicles_.size());
  for (const auto& [id, v] : vehicles_) {
    std::deque<Sample> fresh;
    for (auto it = v.history.rbegin(); it != v.history.rend() && it->n > cursor.n; ++it) {
      fresh.push_front(*it);
    }
    while (fresh.size() > budget) fresh.pop_front();  // the newest matter most
    const bool new_path = cursor.paths[id] != v.path_rev;
    if (fresh.empty() && !new_path) continue;
    for (const Sample& s : fresh) newest = std::max(newest, s.n);
    cursor.paths[id] = v.path_rev;
    vehicles.push_back(vehicle_json(id, v, fresh, new_path));
  }
  cursor.n = std::max(newest, n_);
  return {{"vehicles", std::move(vehicles)}};
}

}  // namespace mpcg::cli::view
