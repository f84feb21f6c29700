#include "envs/outcome.h"

#include <stdexcept>
#include <string>

#include "core/base/names.h"

namespace sdnav::envs {
namespace {

constexpr base::NameTable<Outcome, 4> kOutcomeNames{
    {{"none", Outcome::none}, {"success", Outcome::success}, {"collision", Outcome::collision}, {"stray", Outcome::stray}}};
constexpr base::NameTable<Contact, 4> kContactNames{
    {{"none", Contact::none}, {"ground", Contact::ground}, {"obstacle", Contact::obstacle}, {"boundary", Contact::boundary}}};

// The mode named `text`, else an error naming every word: "<what> must be none, ... or stray, got 'x'".
template <class Mode, std::size_t N>
Mode named(const base::NameTable<Mode, N>& names, std::string_view text, const char* what) {
  if (const auto mode = base::mode_named(names, text)) return *mode;
  throw std::runtime_error(std::string(what) + " must be " + base::joined_names(names, ", ", " or ") + ", got '" +
                           std::string(text) + "'");
}

}  // namespace

std::string_view to_string(Outcome outcome) { return base::name_of(kOutcomeNames, outcome); }
Outcome outcome_from_string(std::string_view text) { return named(kOutcomeNames, text, "outcome"); }

std::string_view to_string(Contact contact) { return base::name_of(kContactNames, contact); }
Contact contact_from_string(std::string_view text) { return named(kContactNames, text, "contact"); }

}  // namespace sdnav::envs
