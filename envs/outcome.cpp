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

std::string_view to_string(Contact contact) {
  switch (contact) {
    case Contact::none: return "none";
    case Contact::ground: return "ground";
    case Contact::obstacle: return "obstacle";
    case Contact::boundary: return "boundary";
  }
  return "none";
}

Contact contact_from_string(std::string_view text) {
  for (Contact c : {Contact::none, Contact::ground, Contact::obstacle, Contact::boundary})
    if (text == to_string(c)) return c;
  throw std::runtime_error("contact must be none, ground, obstacle or boundary, got '" + std::string(text) + "'");
}

}  // namespace sdnav::envs
