#pragma once
// The backend-neutral chart model (MuJoCo's mjv_ scene, libosmscout's painter input): a page in
// millimetres holding primitives whose colours are palette tokens. Page frame: origin top-left,
// x to the right, y down, millimetres. Directions of arcs and symbols are compass degrees:
// clockwise from page-up, which is north on a north-up chart.

#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace vochart::chart {

struct PointMm {
  double x_mm = 0.0;
  double y_mm = 0.0;
  bool operator==(const PointMm&) const = default;
};

struct RectMm {
  double x_mm = 0.0;
  double y_mm = 0.0;
  double width_mm = 0.0;
  double height_mm = 0.0;

  double right_mm() const { return x_mm + width_mm; }
  double bottom_mm() const { return y_mm + height_mm; }
  PointMm centre() const { return {x_mm + width_mm / 2, y_mm + height_mm / 2}; }
  bool contains(PointMm p, double tolerance_mm = 1e-9) const;
  bool contains(const RectMm& r, double tolerance_mm = 1e-9) const;
  bool intersects(const RectMm& r) const;
  /// The rectangle grown by `d_mm` on every side (shrunk for negative d).
  RectMm inflated(double d_mm) const;
  /// The smallest rectangle holding both (an empty rectangle, width 0 and height 0 at the origin,
  /// counts as nothing).
  RectMm united(const RectMm& r) const;
  bool operator==(const RectMm&) const = default;
};

/// The smallest rectangle holding `points`, grown by `pad_mm` on every side; empty for none.
RectMm points_bounds(const std::vector<PointMm>& points, double pad_mm = 0.0);

/// A line style: colour token, width and dash pattern (empty = solid), all in millimetres.
struct StrokeStyle {
  std::string token;
  double width_mm = 0.32;
  std::vector<double> dash_mm;
  double opacity = 1.0;
};

/// A fill: colour token and opacity (S-52 transparency level n: opacity 1 − 0.25·n).
struct FillStyle {
  std::string token;
  double opacity = 1.0;
};

/// A polyline or polygon.
struct Path {
  std::vector<PointMm> points;
  bool closed = false;
  std::optional<StrokeStyle> stroke;
  std::optional<FillStyle> fill;
};

/// An arc of a circle from `from_deg` clockwise through `sweep_deg` (360 = full circle); with
/// `sector`, a fill covers the wedge to the centre instead of the segment.
struct Arc {
  PointMm centre;
  double radius_mm = 1.0;
  double from_deg = 0.0;
  double sweep_deg = 360.0;
  bool sector = false;
  std::optional<StrokeStyle> stroke;
  std::optional<FillStyle> fill;
};

/// Where the anchor point sits on the text: horizontally left/centre/right, vertically on the
/// cap line (top), mid-cap (middle) or the baseline (bottom).
enum class Anchor { TopLeft, Top, TopRight, Left, Centre, Right, BottomLeft, Bottom, BottomRight };

/// One line of text, never rotated (docs/chart-conventions.md). `size_mm` is the font size (em);
/// DejaVu Sans' capital height is 0.729 em.
struct Text {
  std::string text;  ///< UTF-8
  PointMm anchor;
  Anchor align = Anchor::BottomLeft;
  double size_mm = 4.8;
  bool bold = false;
  std::string token = "CHBLK";
  std::optional<FillStyle> backing;  ///< a box behind the text, padded by 0.15 em
};

enum class SymbolKind {
  OwnShip,       ///< double circle, outer diameter `size_mm`, inner half of it
  Target,        ///< isosceles triangle, base 2/3 of its height `size_mm`, centred
  PastPosition,  ///< a filled dot of diameter `size_mm`
  Hazard,        ///< a filled disc of diameter `size_mm` with an outline
};

/// A point symbol at its reference position, sized in millimetres whatever the chart scale.
struct Symbol {
  SymbolKind kind = SymbolKind::Target;
  PointMm centre;
  double heading_deg = 0.0;
  double size_mm = 6.0;
  StrokeStyle stroke;
  std::optional<FillStyle> fill;
};

/// Drawing order (docs/chart-conventions.md "Layer order"); items are drawn by layer, then in
/// insertion order.
enum class Layer {
  Background,
  Graticule,
  Hazards,
  Cones,
  Tracks,
  Targets,
  OwnShip,
  Rings,
  Furniture,
  FurnitureContent,  ///< what sits on furniture panels: inset content, legend samples
  Text,
};

using Shape = std::variant<Path, Arc, Text, Symbol>;

struct Item {
  Layer layer = Layer::Background;
  std::string role;  ///< what it shows, e.g. "own-ship", "target:TS1", "cone:TS1", "label:TS1"
  Shape shape;
};

struct DisplayList {
  double width_mm = 0.0;
  double height_mm = 0.0;
  std::string background_token = "UIBCK";
  /// The PNG resolution this figure is meant for when the caller names none: display figures
  /// 127 DPI (chart::kDefaultDpi), print presets' figures 300 (chart::kPrintDpi).
  double png_dpi = 127.0;
  std::vector<Item> items;

  void add(Layer layer, std::string role, Shape shape);
  /// Items in drawing order (stable by layer). Builders call this once at the end.
  void sort_by_layer();
  /// The first item whose role equals `role`, or null.
  const Item* find(const std::string& role) const;
  /// Every item whose role starts with `prefix`.
  std::vector<const Item*> find_all(const std::string& prefix) const;
  RectMm page() const { return {0.0, 0.0, width_mm, height_mm}; }
};

/// A symbol as the paths and arcs a backend draws (so every backend draws it the same way).
std::vector<Shape> expand_symbol(const Symbol& symbol);

/// A unit direction on the page for a compass course: (sin c, −cos c).
PointMm page_direction(double course_deg);
PointMm offset(PointMm p, PointMm direction, double distance_mm);

/// Every colour token an item uses.
std::vector<std::string> tokens_of(const Item& item);

}  // namespace vochart::chart
