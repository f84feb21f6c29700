// wallfollow: a controller with memory, on the sensors every other policy has (the 12 horizontal
// range finders, the goal vector, the UAV's own motion). A Bug-family algorithm (Bug2, Lumelsky &
// Stepanov 1987; TangentBug, Kamon, Rivlin & Rimon 1998) whose motion to the goal is apf's field:
//
//   to the goal   apf's flight, action for action, while its best goal distance keeps shrinking,
//                 so where apf arrives (ENV-I..IV) this flies as apf does;
//   stuck         no progress for stuck_steps (the field's local minimum in front of a wall):
//                 follow the wall on the side whose end the rays see nearer the goal
//                 (TangentBug's choice), remembering the least goal distance of a wall point seen
//                 since (TangentBug's d_followed; Bug2's hit point);
//   following     keep follow_distance from the nearest wall point (this step's hits and the
//                 remembered ones of the last memory_steps, so a wall's end seen behind still
//                 counts), turning away from the wall while the way ahead is short;
//   leave         the way toward the goal seen free (leave_free_min at least) to a point closer to
//                 the goal than any wall point seen since the hit (TangentBug's d_reach <
//                 d_followed): back to apf, fresh;
//   wrong way     an inner corner with a straight wall longer than any structure's before or
//                 after it (a long wall meeting the world's edge), 1.5 turns round one obstacle,
//                 or longer than the side's step budget (doubled at each switch): follow the same
//                 wall the other way.
//
// No absolute position is needed: the UAV's position relative to the goal is computed each step
// from the observation (goal distance, bearing and heading), and memory is kept in that frame.
//
// Where it is complete and where not (docs/results.md, "A wall-follower with memory"):
//   - Static walls above the cruise altitude: it goes round any obstacle the rays see, leaves
//     only for a point closer to the goal than any wall point seen, and the doubling budget tries
//     both ways round, which is what makes the Bug family complete; not a proof here (rays 30
//     degrees apart can miss a wall's end, a nearby obstacle can take the followed wall's place),
//     and a 300-step mission can end on the long way round a long wall followed the wrong way first.
//   - The world's edge is sensed as a wall; it is recognised by the walls layout's rule (a straight
//     run longer than any structure's wall at an inner corner), not from a map, and the side switch
//     brings the UAV back from it.
//   - Moving obstacles (WALLS-DYNAMIC, ENV-IV) are not modelled: a re-drawn obstacle is followed
//     as if it had always been there, and the hit point's memory may belong to a wall gone since;
//     only the apf field and the short point memory react to the change.
//   - It flies at the cruise altitude and never goes over: in the 3-D worlds where climbing over
//     a low obstacle is shorter (the paper's, whose obstacles the ceiling does not clear), it
//     takes the way round (the walls are taller than the ceiling, so there it is the only way).
#pragma once

#include <memory>

#include "envs/env_config.h"
#include "nets/controllers/baselines.h"
#include "nets/policies/policy.h"

namespace sdnav::nets {

std::unique_ptr<Policy> make_wall_follower_policy(const WallFollowerSettings& settings, const envs::EnvConfig& env);

}  // namespace sdnav::nets
