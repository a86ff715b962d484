#pragma once
// How a replay frames its run (docs/chart-conventions.md "Replays"). The key-frame figures fit
// the ships over the key-frame span, which a whole run leaves (the own ship reaches the edge);
// a replay instead fits every ship over the whole run, or follows the own ship at a fixed scale
// wide enough for every target within the action range.

#include <cstddef>
#include <string_view>

#include "vochart/chart/viewport.hpp"
#include "vochart/sim/result.hpp"

namespace vochart::anim {

enum class ReplayViewMode {
  Auto,    ///< Fit, unless that draws the safety circles smaller than kMinFitRadiusMm: Follow
  Fit,     ///< one view for every frame: every ship over the whole run
  Follow,  ///< centred on the own ship in every frame, one scale for the whole replay
};

/// "auto", "fit" or "follow"; InputError naming `option` and the choices otherwise.
ReplayViewMode parse_replay_view(std::string_view text, std::string_view option = "--view");
/// The name parse_replay_view reads.
std::string_view replay_view_name(ReplayViewMode mode);

/// `auto` fits the whole run unless the smallest safety radius R would be drawn smaller than
/// this on the page: below it the safety circle is smaller than the ship symbols (a 6 mm
/// triangle) and the encounter can no longer be read (1.5 mm: 3 px in the 640 × 480 player).
inline constexpr double kMinFitRadiusMm = 1.5;

/// A replay's framing, decided once for the run.
struct ReplayView {
  ReplayViewMode mode = ReplayViewMode::Fit;  ///< Fit or Follow, never Auto
  /// Fit: every ship at every recorded instant with chart::kViewMarginRadii · R around it.
  chart::WorldBounds whole_run;
  /// Follow: the world shown around the own ship, at least this far in every direction: the
  /// action range (or, without one, the farthest any target gets) plus kViewMarginRadii · R.
  double follow_radius_m = 0.0;
};

/// The framing of `result`'s replay: `requested` resolved (Auto decided) and its extents.
/// Throws PreconditionError for a run without instants.
ReplayView plan_replay_view(const SimResult& result, ReplayViewMode requested);

/// The world box the chart of recorded instant `instant` fits (the chart adds room for the
/// course rose around it): the whole run, or the square of follow_radius_m around the own ship.
chart::WorldBounds replay_frame_bounds(const SimResult& result, const ReplayView& view,
                                       std::size_t instant);

}  // namespace vochart::anim
