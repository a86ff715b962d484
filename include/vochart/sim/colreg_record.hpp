#pragma once
// What the COLREG analysis of a run records per target: its encounters (type, when fixed, when
// passed), the held type at every recorded instant, and one check per rule that applied, with
// its evidence. Plain data; sim/colreg_review.hpp fills it.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "vochart/avoidance/encounter.hpp"

namespace vochart {

/// One encounter with one target: from the instant risk of collision first existed until the
/// target was passed (or the end of the run).
struct EncounterEpisode {
  EncounterType type = EncounterType::None;
  double fixed_s = 0.0;
  std::optional<double> passed_s;  ///< the CPA passage; nothing when the run ended before it
  double end_s = 0.0;              ///< the pass confirmed (no longer held), or the end of the run
  EncounterGeometry at_fix;        ///< the geometry that fixed the type
};

/// One rule judged for one encounter: the verdict, a score in [0, 1] (1 fully met, 0 clearly
/// broken) and the evidence — the deciding value against its threshold, when, and a sentence.
struct RuleCheck {
  std::string rule;  ///< "8", "13", "14", "15", "16", "17"
  bool pass = true;
  double score = 1.0;
  double t_s = 0.0;
  double value = 0.0;
  double threshold = 0.0;
  std::string unit;  ///< of value and threshold: "s", "deg", "m", "R"
  std::string text;
  std::size_t episode = 0;  ///< index into TargetColreg::episodes
};

/// The first action for a target (its first action_for event): when, and to which side.
struct FirstAction {
  double t_s = 0.0;
  int turn = 0;  ///< +1 starboard, −1 port: the demanded course against the heading then
};

struct TargetColreg {
  std::vector<EncounterEpisode> episodes;
  std::optional<FirstAction> first_action;
  std::vector<EncounterType> held;  ///< the type held at each recorded instant
  std::vector<RuleCheck> checks;

  /// The type of the first encounter, None when risk of collision never existed.
  EncounterType encounter() const {
    return episodes.empty() ? EncounterType::None : episodes.front().type;
  }
  std::size_t failures() const;
};

struct ColregRecord {
  std::vector<TargetColreg> targets;  ///< per scenario target
  /// Rule checks failed over all targets.
  std::size_t failures() const;
  std::size_t checks() const;
};

inline std::size_t TargetColreg::failures() const {
  std::size_t n = 0;
  for (const RuleCheck& c : checks) n += c.pass ? 0 : 1;
  return n;
}

inline std::size_t ColregRecord::failures() const {
  std::size_t n = 0;
  for (const TargetColreg& t : targets) n += t.failures();
  return n;
}

inline std::size_t ColregRecord::checks() const {
  std::size_t n = 0;
  for (const TargetColreg& t : targets) n += t.checks.size();
  return n;
}

}  // namespace vochart
