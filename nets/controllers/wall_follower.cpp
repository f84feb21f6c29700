// The wallfollow controller (nets/controllers/wall_follower.h): apf's field, and a boundary follower with
// memory for its local minima.
#include "nets/controllers/wall_follower.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <numbers>
#include <optional>
#include <utility>
#include <vector>

#include "core/base/angles.h"
#include "nets/controllers/flight.h"

namespace sdnav::nets {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDegree = kPi / 180.0;
constexpr double kInfinity = std::numeric_limits<double>::infinity();
// A reading this close to the range finders' reach saw nothing (it is exactly 1 in the observation).
constexpr double kNothingSeen = 0.999;
// A side whose wall the rays see all round (no end in sight) costs this much more than one whose
// end they see (m): the end in sight is the way out TangentBug takes.
constexpr double kClosedSidePenalty = 1000.0;
// A turn wider than this (the way back along the wall after a side switch) goes round on the side
// away from the wall (turn_away_from_wall).
constexpr double kTurnAround = 120.0 * kDegree;
// The rays that look for the followed wall's end: ahead on its side, this far round toward it (rad).
constexpr std::pair<double, double> kOpeningView{15.0 * kDegree, 75.0 * kDegree};

// The UAV in the goal's frame: the goal at the origin, the world's axes.
struct Pose {
  Vec2 position;        // m, the UAV relative to the goal
  double heading = 0;   // rad from the world's +x axis
};

Pose locate(const envs::ObservationFields& p) {
  return {(-p.goal_distance) * unit_at(p.heading + p.goal_bearing), p.heading};
}

struct WallPoint {
  Vec2 point;
  double distance = 0;  // m from the UAV
};

// The rays' hit points of this step and the last few, in the goal's frame: what the UAV knows of
// the walls around it, including a wall's end that has slipped between this step's rays.
class WallMemory {
 public:
  explicit WallMemory(int remembered_steps) : remembered_steps_(remembered_steps) {}

  void clear() { steps_.clear(); }
  void add(std::vector<Vec2> hits) {
    steps_.push_back(std::move(hits));
    while (static_cast<int>(steps_.size()) > remembered_steps_ + 1) steps_.pop_front();
  }

  // The nearest point `accept`ed, if any.
  template <class Accept>
  std::optional<WallPoint> nearest(Vec2 from, Accept accept) const {
    std::optional<WallPoint> best;
    for (const auto& step : steps_)
      for (const Vec2& q : step) {
        const double d = length(q - from);
        if (accept(q) && (!best || d < best->distance)) best = WallPoint{q, d};
      }
    return best;
  }

  // How far the UAV can fly from `from` along `direction` (world frame) before a known point lies
  // within `half_width` of its line; `reach` when none does.
  double clearance(Vec2 from, double direction, double half_width, double reach) const {
    const Vec2 ahead = unit_at(direction);
    double free = reach;
    for (const auto& step : steps_)
      for (const Vec2& q : step) {
        const Vec2 w = q - from;
        const double along = dot(w, ahead);
        if (along > 0 && std::abs(cross(ahead, w)) < half_width) free = std::min(free, along);
      }
    return free;
  }

 private:
  int remembered_steps_;
  std::deque<std::vector<Vec2>> steps_;
};

// The course along the followed wall: how far its tangent has turned in all (a full turn is once
// round an obstacle), and the straight runs between its corners. An inner corner (turning away
// from the wall) with a straight run longer than any structure's wall before or after it is a
// long wall meeting the world's edge: the long wall's gap is the other way, and the edge is
// never the way.
class WallCourse {
 public:
  void restart() { *this = WallCourse{}; }

  // The wall's tangent this step (rad), the side followed, and the distance flown since the last.
  void add(double tangent, int side, double flown, double corner_angle, double edge_run, double leg_min) {
    if (!started_) {
      started_ = true;
      previous_ = run_direction_ = tangent;
      return;
    }
    winding_ += base::wrap_angle(tangent - previous_);
    previous_ = tangent;
    const double turn = base::wrap_angle(tangent - run_direction_);
    if (std::abs(turn) < corner_angle) {
      run_length_ += flown;
      if (after_inner_corner_ && run_length_ > edge_run) met_edge_ = true;
      return;
    }
    // Where the wall is met the tangent jumps: a corner needs a straight run of leg_min before it.
    after_inner_corner_ = side * turn > 0 && run_length_ > leg_min;
    if (after_inner_corner_ && run_length_ > edge_run) met_edge_ = true;
    run_direction_ = tangent;
    run_length_ = 0;
  }

  bool met_edge() const { return met_edge_; }
  // More than `turns` full turns of the tangent: a courtyard's three sides and its gate post turn
  // it by 1.25 turns on the way in, so a round obstacle is only given up on some way past once.
  bool went_round(double turns) const { return std::abs(winding_) > turns * 2 * kPi; }

 private:
  bool started_ = false;
  double previous_ = 0;       // rad, last step's tangent
  double winding_ = 0;        // rad, the tangent's turn in all
  double run_direction_ = 0;  // rad, the tangent at the start of this straight run
  double run_length_ = 0;     // m flown on it
  bool after_inner_corner_ = false;  // the run began at an inner corner
  bool met_edge_ = false;
};

enum class Mode { to_goal, following };

class WallFollowerPolicy : public Policy {
 public:
  WallFollowerPolicy(const WallFollowerSettings& s, const envs::EnvConfig& env)
      : s_(s), env_(env), flight_(s_, env_), field_(make_apf_policy(s_, env_)), memory_(s_.memory_steps) {}

  envs::Action act(const envs::Observation& observation) override {
    const envs::ObservationFields p = envs::decode(observation, env_.observation_scales());
    const Pose pose = locate(p);
    memory_.add(hits(p, pose));
    if (mode_ == Mode::to_goal && field_stuck(p)) {
      start_following(p, pose);
    } else if (mode_ == Mode::following) {
      follow_or_leave(p, pose);
    }
    // Until the field is first stuck this is apf's flight, action for action.
    if (mode_ == Mode::to_goal) return field_->act(observation);
    return follow(p, pose);
  }

  void reset() override {
    field_->reset();
    memory_.clear();
    mode_ = Mode::to_goal;
    restart_progress();
    side_ = 0;
    closest_followed_ = kInfinity;
    follow_steps_ = 0;
    budget_steps_ = 0;
    switches_ = 0;
    last_direction_ = 0;
    wall_distance_.reset();
    course_.restart();
  }

  std::string series() const override { return "wallfollow"; }
  nlohmann::json describe() const override {
    return {{"kind", "controller"},
            {"name", "wallfollow"},
            {"settings", BaselineSettings{{}, {}, s_}.to_json()["wallfollow"]}};
  }

 private:
  std::vector<Vec2> hits(const envs::ObservationFields& p, const Pose& pose) const {
    std::vector<Vec2> out;
    for (int i = 0; i < envs::kRangeFinderCount; ++i)
      if (sees_wall(p, i)) out.push_back(ray_hit(p, pose, i));
    return out;
  }
  bool sees_wall(const envs::ObservationFields& p, int i) const {
    return p.ranges[i] < kNothingSeen * env_.range_finder_max_range;
  }
  Vec2 ray_hit(const envs::ObservationFields& p, const Pose& pose, int i) const {
    return pose.position + p.ranges[i] * unit_at(pose.heading + env_.range_finder_angles[i]);
  }

  // ---- to the goal ----------------------------------------------------------------------------

  void restart_progress() {
    progress_mark_ = kInfinity;
    steps_without_progress_ = 0;
  }

  // The field's local minimum: its goal distance has not shrunk by progress_distance for
  // stuck_steps. The climb (no horizontal speed) and the descent onto the goal do not count.
  bool field_stuck(const envs::ObservationFields& p) {
    if (flight_.climbing(p) || flight_.final_approach(p)) return false;
    if (p.goal_distance < progress_mark_ - s_.progress_distance) {
      progress_mark_ = p.goal_distance;
      steps_without_progress_ = 0;
      return false;
    }
    return ++steps_without_progress_ >= s_.stuck_steps;
  }

  void start_following(const envs::ObservationFields& p, const Pose& pose) {
    mode_ = Mode::following;
    closest_followed_ = closest_wall_point();
    side_ = choose_side(p, pose);
    follow_steps_ = 0;
    budget_steps_ = s_.follow_budget_steps;
    switches_ = 0;
    last_direction_ = pose.heading;
    course_.restart();
  }

  // TangentBug's choice: the side over whose end, as far as the rays see the wall, the way to the
  // goal is shorter. +1 goes round with the wall on the right (turning left), as apf's side does.
  int choose_side(const envs::ObservationFields& p, const Pose& pose) const {
    int nearest = 0;
    for (int i = 1; i < envs::kRangeFinderCount; ++i)
      if (p.ranges[i] < p.ranges[nearest]) nearest = i;
    if (!sees_wall(p, nearest)) return p.goal_bearing >= 0 ? 1 : -1;
    return way_over_end(p, pose, nearest, 1) <= way_over_end(p, pose, nearest, -1) ? 1 : -1;
  }

  // Walks the rays from the nearest one, counter-clockwise for turn = +1 (the rays are laid out
  // counter-clockwise, envs::default_range_finder_angles), while they still hit: the last hit is
  // the wall's end on that side as far as the rays see. The way is UAV -> end -> goal.
  double way_over_end(const envs::ObservationFields& p, const Pose& pose, int nearest, int turn) const {
    constexpr int n = envs::kRangeFinderCount;
    int last = nearest;
    bool open = false;
    for (int k = 1; k <= n / 2 && !open; ++k) {
      const int i = ((nearest + turn * k) % n + n) % n;
      open = !sees_wall(p, i);
      if (!open) last = i;
    }
    const Vec2 end = ray_hit(p, pose, last);
    return length(end - pose.position) + length(end) + (open ? 0.0 : kClosedSidePenalty);
  }

  // ---- following ------------------------------------------------------------------------------

  void follow_or_leave(const envs::ObservationFields& p, const Pose& pose) {
    ++follow_steps_;
    closest_followed_ = std::min(closest_followed_, closest_wall_point());
    if (reachable_distance(p, pose) < closest_followed_ - s_.leave_margin) {
      mode_ = Mode::to_goal;
      field_->reset();
      restart_progress();
      return;
    }
    // The edge only on the first side: on the way back the corner where the long wall meets the
    // edge and the long wall itself would look like another.
    const bool met_edge = switches_ == 0 && course_.met_edge();
    if (met_edge || course_.went_round(s_.round_turns) || follow_steps_ > budget_steps_) {
      // The same wall on the other hand: turn round along it.
      ++switches_;
      side_ = -side_;
      last_direction_ = base::wrap_angle(last_direction_ + kPi);
      budget_steps_ *= 2;
      follow_steps_ = 0;
      course_.restart();
    }
  }

  // The goal distance of the known wall point nearest the goal (TangentBug's d_followed is the
  // least of these since the hit).
  double closest_wall_point() const {
    const auto q = memory_.nearest(Vec2{}, [](Vec2) { return true; });
    return q ? q->distance : kInfinity;
  }

  // TangentBug's d_reach: the goal distance of the farthest point the UAV sees free on its way to
  // the goal (0 when it sees the goal itself free); infinite when the way is free for less than
  // leave_free_min (and the goal is farther), since that point is at the wall, the field's minimum.
  double reachable_distance(const envs::ObservationFields& p, const Pose& pose) const {
    const double free = std::min(clearance(pose, angle_of((-1.0) * pose.position)), s_.leave_clearance);
    if (free < std::min(p.goal_distance, s_.leave_free_min)) return kInfinity;
    return std::max(0.0, p.goal_distance - free);
  }

  double clearance(const Pose& pose, double direction) const {
    return memory_.clearance(pose.position, direction, s_.corridor_half_width, env_.range_finder_max_range);
  }

  envs::Action follow(const envs::ObservationFields& p, const Pose& pose) {
    const double direction = follow_direction(p, pose);
    const double turn = turn_away_from_wall(pose, base::wrap_angle(direction - pose.heading));
    double speed = follow_speed(clearance(pose, direction), turn);
    if (wall_distance_ && opening_ahead(p, *wall_distance_)) speed = std::min(speed, s_.corner_speed);
    return flight_.to_action(flight_.command(p, turn, speed), p);
  }

  // A turn of more than kTurnAround (after a side switch, the way back along the same wall) goes
  // round on the side away from the nearest wall point: the shorter way may sweep through the wall.
  double turn_away_from_wall(const Pose& pose, double turn) const {
    if (std::abs(turn) <= kTurnAround) return turn;
    const auto wall = memory_.nearest(pose.position, [](Vec2) { return true; });
    if (!wall) return turn;
    const double wall_side = base::wrap_angle(angle_of(wall->point - pose.position) - pose.heading);
    const double size = std::min(std::abs(turn), kPi - 1e-6);  // -pi would wrap round to +pi
    return wall_side > 0 ? -size : size;
  }

  // follow_speed on a straight wall, slower where the way ahead is short (it can stop before it)
  // and down to corner_speed where the wall turns by a full step's heading change or more.
  double follow_speed(double clearance_ahead, double turn) const {
    const double free = std::max(0.0, clearance_ahead - s_.stop_distance);
    const double fast = std::max(s_.min_speed, s_.follow_speed);
    const double sharpness = std::min(1.0, std::abs(turn) / env_.max_heading_change);
    const double cap = fast + sharpness * (std::min(s_.corner_speed, fast) - fast);
    const double stoppable = braking_rate(free, env_.max_speed_change * s_.braking_margin);
    return std::clamp(stoppable, s_.min_speed, std::max(s_.min_speed, cap));
  }

  // Along the wall's tangent at its nearest point on the wall's side, turned toward the wall when
  // farther than follow_distance and away when nearer; then away from the wall until the way
  // ahead is free for front_clearance. With no wall in memory, back toward where it was.
  double follow_direction(const envs::ObservationFields& p, const Pose& pose) {
    const auto wall = memory_.nearest(pose.position, [&](Vec2 q) { return on_wall_side(pose, q); });
    double direction = last_direction_ - side_ * s_.turn_step_deg * kDegree;
    wall_distance_.reset();
    if (wall) {
      wall_distance_ = wall->distance;
      const double tangent = angle_of(wall->point - pose.position) + side_ * kPi / 2;
      course_.add(tangent, side_, p.speed, s_.corner_angle_deg * kDegree, s_.edge_run_length, s_.corner_leg_min);
      const double error = (wall->distance - s_.follow_distance) / s_.follow_distance;
      const double limit = s_.max_correction_deg * kDegree;
      direction = tangent - side_ * std::clamp(s_.steering_gain * error, -limit, limit);
    }
    const double step = s_.turn_step_deg * kDegree;
    for (double turned = 0; turned < 2 * kPi && clearance(pose, direction) < s_.front_clearance; turned += step)
      direction += side_ * step;
    last_direction_ = base::wrap_angle(direction);
    return last_direction_;
  }

  // A point on the followed wall's side of the way flown, side_view_deg or more round from straight
  // ahead: in a street the wall across is not the one followed, and the wall beyond a gate ahead
  // does not pull the UAV past the gate (the wall ahead is the front clearance's business).
  bool on_wall_side(const Pose& pose, Vec2 q) const {
    const double relative = base::wrap_angle(angle_of(q - pose.position) - last_direction_);
    return side_ * relative <= -s_.side_view_deg * kDegree;
  }

  // The rays ahead on the wall's side read far more than a wall going on at its distance would
  // give: the wall ends (a gate, a gap, its end) within a few steps, to be turned round slowly.
  bool opening_ahead(const envs::ObservationFields& p, double wall_distance) const {
    for (int i = 0; i < envs::kRangeFinderCount; ++i) {
      const double toward_wall = -side_ * base::wrap_angle(env_.range_finder_angles[i]);
      if (toward_wall < kOpeningView.first || toward_wall > kOpeningView.second) continue;
      if (p.ranges[i] > s_.opening_ratio * wall_distance / std::sin(toward_wall)) return true;
    }
    return false;
  }

  WallFollowerSettings s_;
  envs::EnvConfig env_;
  Flight flight_;
  std::unique_ptr<Policy> field_;  // apf with this controller's field settings
  WallMemory memory_;

  Mode mode_ = Mode::to_goal;
  // To the goal: the goal distance at the last progress and the steps since.
  double progress_mark_ = kInfinity;
  int steps_without_progress_ = 0;
  // Following: the side (+1 the wall on the right), the least goal distance of a wall point seen
  // since the hit, the steps on this side and its budget, the side switches, and the last
  // direction flown (rad).
  int side_ = 0;
  double closest_followed_ = kInfinity;  // m, TangentBug's d_followed
  int follow_steps_ = 0;
  int budget_steps_ = 0;
  int switches_ = 0;  // of side since the hit
  double last_direction_ = 0;
  std::optional<double> wall_distance_;  // m to the followed wall this step, when in memory
  WallCourse course_;
};

}  // namespace

std::unique_ptr<Policy> make_wall_follower_policy(const WallFollowerSettings& settings, const envs::EnvConfig& env) {
  validate_wall_follower(settings);
  return std::make_unique<WallFollowerPolicy>(settings, env);
}

}  // namespace sdnav::nets
