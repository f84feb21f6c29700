// Three non-learning controllers that see exactly what the agents see, so that the
// difficulty of the world is visible beside the learned policies:
//
//   straight  climb to the cruise altitude, turn toward the goal, fly at cruise speed, brake to a
//             stop above the goal and descend onto it. Reads only s_u and s_g.
//   apf       the same flight envelope, but the horizontal direction comes from an artificial
//             potential field: attraction to the goal, repulsion from short range-finder readings,
//             and a tangential escape term (side kept with hysteresis) against the local minimum
//             in front of an obstacle that lies between the UAV and the goal.
//   wallfollow  apf's field while it makes progress, and a Bug-family escape with memory from its
//             local minima: boundary following along the wall the rays see, left when closer to
//             the goal than where the wall was met (nets/controllers/wall_follower.h).
//
// Both read the observation through envs::decode (envs/observation.h), in metres and radians,
// including the UAV's own altitude (s_u), which decides when the climb to cruise altitude is over.
//
// Every gain is a named setting; data/configs/baselines.json holds the tuned values, which are also
// the built-in defaults below (a test checks that they agree). docs/results.md gives the tuning
// seeds and the numbers.
#pragma once

#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "envs/env_config.h"
#include "envs/observation.h"
#include "nets/policies/policy.h"

namespace sdnav::nets {

// The flight envelope both controllers share: cruise altitude, speeds, the stop above the goal.
struct FlightSettings {
  double cruise_below_ceiling = 0.0;  // m: cruise altitude = ceiling - this (0: the ceiling hold)
  double climb_speed = 0.0;           // m/step horizontal speed while still below cruise altitude
  double cruise_speed = 50.0;         // m/step (the world's max_speed caps it)
  double turn_angle_deg = 90.0;       // desired direction farther off than this: fly at turn_speed
  double turn_speed = 5.0;            // m/step
  double braking_margin = 0.8;        // fraction of the world's max deceleration used to plan the stop
  double descent_radius = 20.0;       // m: descend to the goal's altitude once horizontally this close
  double vertical_braking_margin = 0.8;  // the same for the climb rate
};

struct StraightSettings : FlightSettings {};

struct ApfSettings : FlightSettings {
  ApfSettings() { cruise_speed = 30.0; }  // tuned: slower than straight, so it can turn in time
  double attraction_gain = 1.0;       // weight of the unit vector toward the goal
  double influence_distance = 50.0;   // m: readings shorter than this repel
  double repulsion_gain = 0.25;       // repulsion of ray i: gain * (influence / range_i - 1)
  double tangential_gain = 1.0;       // escape term along the obstacle, times the repulsion's size
  int release_steps = 3;              // steps without repulsion before the escape side is forgotten
  double goal_relief_distance = 50.0; // m: repulsion scaled by min(1, goal distance / this)
  double slow_distance = 120.0;       // m: clearance along the chosen direction below which it slows
  double stop_distance = 20.0;        // m: clearance at which it flies at min_speed
  double min_speed = 5.0;             // m/step
};

// apf's field for the motion to the goal (its settings, its defaults), and the follower's own.
struct WallFollowerSettings : ApfSettings {
  // The field is stuck: its best goal distance has not shrunk by progress_distance for stuck_steps.
  int stuck_steps = 12;
  double progress_distance = 20.0;    // m
  // Boundary following.
  double follow_distance = 30.0;      // m kept from the nearest wall point
  double follow_speed = 25.0;         // m/step along a straight wall (slower where the way ahead is short)
  double corner_speed = 10.0;         // m/step where the way along the wall turns by a step's full turn
  double steering_gain = 1.0;         // turn toward (away from) the wall per follow_distance too far (near)
  double max_correction_deg = 60.0;   // the most that distance error turns it off the wall's tangent
  double corridor_half_width = 20.0;  // m: a wall point nearer than this to a direction's line blocks it
  double front_clearance = 45.0;      // m a direction must be free ahead, else it turns away from the wall
  double turn_step_deg = 15.0;        // the step of that turn
  double side_view_deg = -30.0;       // the followed wall's points lie at least this far round from ahead
                                      //   toward its side (negative: a little past ahead, where the wall met is)
  double opening_ratio = 1.5;         // a ray ahead on the wall's side reading this many times what the
                                      //   wall at its distance would give: the wall ends, fly corner_speed
  int memory_steps = 8;               // steps a ray's hit point is remembered (its corner seen behind)
  // Leaving the wall (TangentBug): the farthest point seen free toward the goal (at most
  // leave_clearance away) is closer to the goal by leave_margin than any wall point seen since the
  // hit, and the way is free for leave_free_min at least (or up to the goal when nearer).
  double leave_margin = 10.0;         // m
  double leave_clearance = 100.0;     // m
  double leave_free_min = 60.0;       // m
  // The wrong way round: an inner corner with a straight run of more than edge_run_length before
  // or after it (a long wall meeting the world's edge; a turn of corner_angle_deg is a corner),
  // round_turns turns of the wall's tangent (round an obstacle and on), or longer than
  // follow_budget_steps on one side (a budget that doubles at each switch). (How far it has gone
  // from the goal says nothing: the way to a long wall's gap leads away from the goal too.)
  double edge_run_length = 450.0;     // m, longer than any structure's wall (walls.size_max 300 m)
  double corner_angle_deg = 60.0;
  double corner_leg_min = 100.0;      // m of straight run before a corner (where the wall is met, none)
  double round_turns = 1.5;
  int follow_budget_steps = 200;
};

struct BaselineSettings {
  StraightSettings straight;
  ApfSettings apf;
  WallFollowerSettings wall_follower;  // JSON key "wallfollow", as --policy names it

  nlohmann::json to_json() const;
  // {"straight": {...}, "apf": {...}, "wallfollow": {...}}; keys absent keep the built-in
  // default; an unknown key, a wrong type or an out-of-range value throws naming it.
  static BaselineSettings from_json(const nlohmann::json& j);
  void validate() const;
};

// Throws naming the key ("wallfollow.follow_speed") of an out-of-range setting.
void validate_wall_follower(const WallFollowerSettings& settings);

// Reads a baselines.json (data/configs/baselines.json is the tuned one).
BaselineSettings read_baseline_settings(const std::string& path);

std::unique_ptr<Policy> make_straight_policy(const StraightSettings& settings, const envs::EnvConfig& env);
std::unique_ptr<Policy> make_apf_policy(const ApfSettings& settings, const envs::EnvConfig& env);

}  // namespace sdnav::nets
