#include "envs/outcome.h"

#include <stdexcept>
#include <string>

namespace sdnav::envs {

std::string_view to_string(Outcome outcome) {
  switch (outcome) {
    case Outcome::none: return "none";
    case Outcome::success: return "success";
    case Outcome::collision: return "collision";
    case Outcome::stray: return "stray";
  }
  return "none";
}

Outcome outcome_from_string(std::string_view text) {
  for (Outcome o : {Outcome::none, Outcome::success, Outcome::collision, Outcome::stray})
    if (text == to_string(o)) return o;
  throw std::runtime_error("outcome must be none, success, collision or stray, got '" + std::string(text) + "'");
}

}  // namespace sdnav::envs
