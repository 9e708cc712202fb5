// Every key of a job file with its type, unit, default and meaning: the
// table behind the job reference (docs/jobs.md), `twbmr template` and the
// test that keeps both equal to what the readers of io/ read.
#pragma once

#include <string>
#include <vector>

namespace twbmr {

struct JobKey {
  // Where the key stands: its dotted path with list items as "[]"
  // ("scenarios[].reference"). A <placeholder> segment stands for any name
  // of its kind: <gain>, <parameter>, <metric> or <torque>.
  std::string place;
  std::string key;      // the key itself, or a placeholder
  std::string type;     // number, integer, text, true/false, mapping, list, ...
  std::string unit;     // SI unit, empty when none
  std::string fallback; // the value when the key is absent; "required" when it must be given
  std::string meaning;
};

// Places that take the keys of another: a scenario's controller, plant and
// sensors override the job's, and robustness: is read as a stage's cost.
struct PlaceAlias {
  std::string place, same_as;
};

const std::vector<JobKey>& JobKeys();
const std::vector<PlaceAlias>& PlaceAliases();

// The names a placeholder stands for ("<gain>" -> kx ... zeta, eps, boundary_layer).
std::vector<std::string> PlaceholderNames(const std::string& placeholder);

// The place of the table an observed place is documented under: aliases
// resolved and names replaced by their placeholder
// ("scenarios[].controller" -> "controller",
// "tuning.stages[].free.c3" -> "tuning.stages[].free.<gain>").
std::string DocumentedPlace(const std::string& place);

// The entry documenting `key` read at `place` (as the reader names them),
// or nullptr.
const JobKey* FindJobKey(const std::string& place, const std::string& key);

// docs/jobs.md: the reference, one table per place.
std::string FormatJobReference();

}  // namespace twbmr
