#include "envs/uav_env.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/base/angles.h"
#include "envs/range_finder.h"
#include "envs/scene_generator.h"

namespace sdnav::envs {
namespace {

float clamp_action(float a) { return std::isnan(a) ? 0.0f : std::clamp(a, -1.0f, 1.0f); }

}  // namespace

UavEnv::UavEnv(EnvConfig config, uint64_t seed) : base_config_(std::move(config)), rng_(seed) {
  base_config_.validate();
  config_ = base_config_;
  scene_ = empty_scene(config_);
  scene_.obstacle_sets.push_back({});
}

ResetResult UavEnv::reset(uint64_t seed) {
  rng_ = base::Rng(seed);
  return reset();
}

ResetResult UavEnv::reset() {
  done_ = true;  // a reset that throws (no valid task in the settings) leaves no episode to step
  config_ = base_config_;
  scene_ = generate_scene(config_, rng_);
  replaying_ = false;
  return begin_episode();
}

ResetResult UavEnv::reset(const Scene& scene) {
  done_ = true;  // a reset that throws (a scene this world cannot hold) leaves no episode to step
  if (scene.obstacle_sets.empty() || scene.obstacle_sets.front().from_step != 0)
    throw std::runtime_error("scene must have an obstacle set with from_step 0");
  if (!(scene.size_x > 0 && scene.size_y > 0 && scene.ceiling > 0 && scene.max_range > 0))
    throw std::runtime_error("scene world size, ceiling and range must be positive");
  // The scene's world settings govern this episode (and any refresh drawn beyond its sets).
  config_ = base_config_;
  config_.ceiling = scene.ceiling;
  config_.range_finder_max_range = scene.max_range;
  config_.range_finder_angles = scene.angles_rad;
  if (scene.size_x == scene.size_y) config_.area_factor = std::pow(scene.size_x / config_.area_side, 2);
  scene_ = scene;
  replaying_ = true;
  return begin_episode();
}

ResetResult UavEnv::begin_episode() {
  activate_set(0);
  uav_ = UavState{scene_.start, base::wrap_angle(scene_.start_heading), config_.initial_speed, 0.0};
  for (int i = 0; i < kRangeFinderCount; ++i) {
    angle_cos_[i] = std::cos(scene_.angles_rad[i]);
    angle_sin_[i] = std::sin(scene_.angles_rad[i]);
  }
  update_heading_trig();
  step_ = 0;
  done_ = false;
  previous_distance_ = approach_distance();
  const auto ranges = read_ranges(&previous_nearest_);
  return {observe(ranges), make_info(ranges)};
}

void UavEnv::activate_set(size_t index) {
  active_set_ = index;
  grid_.build(scene_.obstacle_sets[index].obstacles, scene_.size_x, scene_.size_y, config_.grid_period);
}

void UavEnv::refresh_obstacles() {
  const std::vector<KeepOut> keep_outs{{uav_.position.x, uav_.position.y, config_.refresh_clearance},
                                       {scene_.goal.x, scene_.goal.y, config_.refresh_clearance}};
  scene_.obstacle_sets.push_back({step_, refreshed_obstacles(config_, rng_, keep_outs, obstacles())});
  activate_set(scene_.obstacle_sets.size() - 1);
}

// Eq. (1): the new speed, heading and climb rate, used for this step's move; returns where the move
// would end, the autopilot holding the ceiling and the floor (no collision there: the climb stops).
Vec3 UavEnv::apply_action(const Action& action) {
  uav_.speed = std::clamp(uav_.speed + clamp_action(action[kSpeedChange]) * config_.max_speed_change, config_.min_speed,
                          config_.max_speed);
  uav_.heading = base::wrap_angle(uav_.heading + clamp_action(action[kHeadingChange]) * config_.max_heading_change);
  update_heading_trig();
  uav_.climb = std::clamp(uav_.climb + clamp_action(action[kClimbRateChange]) * config_.max_climb_rate_change,
                          -config_.max_climb_rate, config_.max_climb_rate);
  const Vec3& from = uav_.position;
  Vec3 to{from.x + uav_.speed * heading_cos_, from.y + uav_.speed * heading_sin_, from.z + uav_.climb};
  if (to.z > scene_.ceiling) {
    to.z = scene_.ceiling;
    uav_.climb = 0.0;
  }
  if (config_.altitude_floor > 0 && to.z < config_.altitude_floor) {  // a floor, when the world has one
    to.z = config_.altitude_floor;
    uav_.climb = 0.0;
  }
  return to;
}

// Whichever comes first along the move: the goal's sphere (success) or a contact (collision).
UavEnv::MoveEnd UavEnv::end_of_move(const Vec3& from, const Vec3& to) const {
  const Vec3 move = to - from;
  const double length = norm(move);
  const Hit hit = length > 0 ? first_contact(from, (1.0 / length) * move, length) : Hit::nothing();
  const auto arrival = segment_enters_sphere(from, to, scene_.goal, config_.arrival_radius);
  if (arrival && *arrival * length <= hit.distance) return {Outcome::success, Contact::none, *arrival};
  if (hit.distance <= length) return {Outcome::collision, hit.what, length > 0 ? hit.distance / length : 0.0};
  return {};
}

StepResult UavEnv::step(const Action& action) {
  if (done_) throw std::runtime_error("step called on a finished episode (call reset first)");
  const Vec3 from = uav_.position;
  const Vec3 to = apply_action(action);
  const MoveEnd end = end_of_move(from, to);
  uav_.position = from + end.travelled * (to - from);
  ++step_;
  Outcome outcome = end.outcome;
  const bool refreshed = outcome == Outcome::none && maybe_refresh();

  double min_range = 0;
  const auto ranges = read_ranges(&min_range);
  const double distance = norm(scene_.goal - uav_.position);
  if (outcome == Outcome::none && distance > config_.stray_distance) outcome = Outcome::stray;
  StepResult result;
  result.terminated = outcome != Outcome::none;
  result.truncated = !result.terminated && step_ >= config_.max_steps;
  if (result.truncated) outcome = Outcome::stray;
  result.info = make_info(ranges);
  result.info.outcome = outcome;
  result.info.contact = end.contact;
  result.info.refreshed = refreshed;
  const double approach = approach_distance();
  result.info.reward = compute_reward(config_, {previous_distance_, approach, distance, previous_nearest_, min_range,
                                                uav_.position.z, uav_.speed, outcome});
  result.reward = result.info.reward.total();
  result.observation = observe(ranges);
  previous_distance_ = approach;
  previous_nearest_ = min_range;
  done_ = result.terminated || result.truncated;
  return result;
}

bool UavEnv::maybe_refresh() {
  // A saved scene's next set takes effect at its own step; past the saved sets (or in a fresh
  // episode) a dynamic world draws a new set every refresh_interval steps.
  if (active_set_ + 1 < scene_.obstacle_sets.size()) {
    if (scene_.obstacle_sets[active_set_ + 1].from_step > step_) return false;
    activate_set(active_set_ + 1);
    return true;
  }
  if (config_.refresh_interval <= 0 || step_ % config_.refresh_interval != 0) return false;
  refresh_obstacles();
  return true;
}

UavEnv::Hit UavEnv::first_contact(Vec3 from, Vec3 dir, double length) const {
  Hit hit = Hit::nothing();
  const auto nearer = [&](double t, Contact what) {  // ties keep the earlier kind
    if (t < hit.distance) hit = {t, what};
  };
  // The ground: z = 0 reached along the move.
  if (dir.z < 0) {
    const double t = from.z / -dir.z;
    if (t <= length) nearer(t, Contact::ground);
  }
  if (auto t = ray_exit_rectangle(scene_.size_x, scene_.size_y, from, dir, length)) nearer(*t, Contact::boundary);
  const double half = 0.5 * length;
  const double lowest = std::min(from.z, from.z + length * dir.z);
  const auto& obstacles = this->obstacles();
  grid_.for_each_near(from.x + half * dir.x, from.y + half * dir.y, half, [&](int i) {
    if (obstacles[i].height < lowest) return;  // the whole move passes above it
    if (auto t = ray_hit(obstacles[i], from, dir, std::min(hit.distance, length))) nearer(*t, Contact::obstacle);
  });
  return hit;
}

void UavEnv::update_heading_trig() {
  heading_cos_ = std::cos(uav_.heading);
  heading_sin_ = std::sin(uav_.heading);
}

std::array<double, kRangeFinderCount> UavEnv::read_ranges(double* nearest_for_reward) const {
  const double range = scene_.max_range;
  const double depth = config_.range_finder_beam_depth;
  Ranges ranges;
  ranges.fill(range);
  const RayFan fan = RayFan::rotated(angle_cos_, angle_sin_, heading_cos_, heading_sin_);
  const Vec3 p = uav_.position;
  const auto& obstacles = this->obstacles();
  grid_.for_each_near(p.x, p.y, range, [&](int k) {
    const Obstacle& o = obstacles[k];
    // Horizontal rays see only obstacles that reach the UAV's altitude (or, with a beam depth,
    // come within that depth below it), and only within range.
    const double reach = range + o.footprint_radius();
    const double dx = o.x - p.x, dy = o.y - p.y;
    if (o.height < p.z - depth || dx * dx + dy * dy > reach * reach) return;
    if (o.height >= p.z) {
      cast_fan(o, p, fan, ranges);
      return;
    }
    // Below the UAV: the slant distance to the top edge along each ray's bearing.
    Ranges flat;
    flat.fill(range);
    cast_fan(o, {p.x, p.y, o.height}, fan, flat);
    const double drop = p.z - o.height;
    for (int i = 0; i < kRangeFinderCount; ++i)
      if (flat[i] < range) ranges[i] = std::min(ranges[i], std::hypot(flat[i], drop));
  });
  if (nearest_for_reward && !config_.walls_in_obstacle_reward)
    *nearest_for_reward = *std::min_element(ranges.begin(), ranges.end());
  const bool near_wall = std::min({p.x, p.y, scene_.size_x - p.x, scene_.size_y - p.y}) < range;
  if (config_.sense_boundary && near_wall) cast_fan_to_walls(scene_.size_x, scene_.size_y, p, fan, ranges);
  if (nearest_for_reward && config_.walls_in_obstacle_reward)
    *nearest_for_reward = *std::min_element(ranges.begin(), ranges.end());
  return ranges;
}

double UavEnv::approach_distance() const {
  const Vec3 d = scene_.goal - uav_.position;
  if (config_.approach_distance == ApproachDistance::horizontal) return std::sqrt(d.x * d.x + d.y * d.y);
  return norm(d);
}

Observation UavEnv::observe(const std::array<double, kRangeFinderCount>& ranges) const {
  ObservationFields f;
  f.speed = uav_.speed;
  f.heading = uav_.heading;
  f.climb_rate = uav_.climb;
  f.altitude = uav_.position.z;
  f.ranges = ranges;
  const Vec3 d = scene_.goal - uav_.position;
  f.goal_distance = std::sqrt(d.x * d.x + d.y * d.y);
  f.goal_dz = d.z;
  f.goal_bearing = f.goal_distance > 0 ? base::wrap_angle(std::atan2(d.y, d.x) - uav_.heading) : 0.0;
  f.goal_elevation = std::atan2(d.z, f.goal_distance);
  // config_ holds the episode's ceiling and range (a replayed scene's own, see reset(scene)).
  return encode(f, config_.observation_scales());
}

StepInfo UavEnv::make_info(const std::array<double, kRangeFinderCount>& ranges) const {
  StepInfo info;
  info.distance_to_goal = norm(scene_.goal - uav_.position);
  info.step = step_;
  info.uav = uav_;
  info.ranges = ranges;
  return info;
}

}  // namespace sdnav::envs
