#pragma once
// Greedy label placement: each label tries the eight places around what it names, nearest first,
// and takes the first that stays inside its area, clear of every box placed or blocked so far
// (symbols, lines, other labels) and nearer what it names than anything else labelled. When
// none of those is free it moves farther out with a leader line back to what it names; only when
// nothing is free does it take the place with the least overlap, or (an optional label, see
// place_if_free) is left out.

#include <optional>
#include <span>
#include <vector>

#include "vochart/chart/text_metrics.hpp"

namespace vochart::chart::detail {

/// A placed label and, when it was moved from its natural place, the leader line to draw.
struct PlacedLabel {
  Text text;
  std::optional<std::pair<PointMm, PointMm>> leader;  ///< from near what it names to the label
  bool free = true;  ///< false: no free place was found, this one overlaps the least
};

class LabelPlacer {
 public:
  LabelPlacer(RectMm area, const TextMetrics& metrics) : area_(area), metrics_(metrics) {}

  /// Keeps labels off a box (a symbol, a panel); leader lines do not cross it either.
  void block(const RectMm& box) {
    boxes_.push_back(box);
    solid_.push_back(box);
  }
  /// Keeps labels off a small mark that a leader line may cross (a past-position dot, which
  /// lies on a track the leader may cross anyway).
  void block_mark(const RectMm& box) { boxes_.push_back(box); }
  /// Keeps labels off a line: small boxes along it (leader lines may cross lines). A `soft` line
  /// (a safety circle, a ring, a cone's edge) only loses ties: a label may cross it rather than
  /// move away from what it names.
  void block_segment(PointMm a, PointMm b, double width_mm, bool soft = false);
  /// Another thing that is labelled (a ship): labels placed without a leader stay nearer what
  /// they name than any of these.
  void add_anchor(PointMm p) { anchors_.push_back(p); }
  /// Places `text` next to `at`, at least `gap_mm` away (pass the symbol's radius plus a gap),
  /// and blocks its box (and its leader line). The text's own anchor and align are replaced.
  PlacedLabel place_with_leader(const Text& text, PointMm at, double gap_mm);
  /// The same for a label the chart can do without: placed (and blocked) only where it is free,
  /// nothing otherwise.
  std::optional<PlacedLabel> place_if_free(const Text& text, PointMm at, double gap_mm);
  /// The same without leader lines: farther places are tried as they are (plot markers).
  Text place(const Text& text, PointMm at, double gap_mm) {
    return keep(place_near(text, at, gap_mm, false)).text;
  }
  /// Places `text` centred on the first of `candidates` where it is free (a ring's label on the
  /// ring); nothing when none is free.
  std::optional<Text> place_on(const Text& text, std::span<const PointMm> candidates);
  /// Blocks an already positioned text's box and returns it unchanged.
  const Text& fixed(const Text& text);
  const std::vector<RectMm>& boxes() const { return boxes_; }

 private:
  PlacedLabel place_near(const Text& text, PointMm at, double gap_mm, bool leaders);
  double overlap_mm2(const RectMm& box) const;
  double soft_overlap_mm2(const RectMm& box) const;
  /// Whether a box placed for `at` lies nearer another anchor than `at`.
  bool nearer_another(const RectMm& box, PointMm at) const;
  /// Whether a leader line crosses a symbol or a label (other than the symbol at `named`).
  bool crosses_solid(PointMm a, PointMm b, PointMm named) const;
  void keep(const RectMm& box) {
    boxes_.push_back(box);
    solid_.push_back(box);
  }
  /// Blocks a placed label's box and its leader line.
  const PlacedLabel& keep(const PlacedLabel& placed);
  RectMm area_;
  const TextMetrics& metrics_;
  std::vector<RectMm> boxes_;  ///< everything labels keep off
  std::vector<RectMm> solid_;  ///< symbols and labels: what leader lines keep off
  std::vector<RectMm> soft_;   ///< lines labels may cross
  std::vector<PointMm> anchors_;
};

/// The distance from a point to a rectangle (0 inside).
double distance_to_box_mm(PointMm p, const RectMm& box);
/// The point of a rectangle nearest a point.
PointMm nearest_on_box(PointMm p, const RectMm& box);

}  // namespace vochart::chart::detail
