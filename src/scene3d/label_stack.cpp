#include "label_stack.hpp"

#include <algorithm>

#include "vochart/chart/text_metrics.hpp"
#include "vochart/scene3d/camera.hpp"

namespace vochart::scene3d {

void LabelStack::place(Label& label) {
  constexpr float kCapEm = static_cast<float>(chart::kCapHeightEm);
  const Eigen::Vector2f at =
      project(scene_.camera, scene_.width_px, scene_.height_px, label.anchor).px;
  const float width = static_cast<float>(
      chart::default_text_metrics().width_mm(label.text, label.cap_height_px / kCapEm, false));
  const float pitch = 0.5f * label.cap_height_px;  // moved in small steps to just clear
  // Capitals, descenders and the halo around them, so stacked lines keep a gap.
  const float pad = 0.25f * label.cap_height_px;
  const auto box_at = [&](const Eigen::Vector2f& p) {
    return Eigen::AlignedBox2f(p - Eigen::Vector2f(0.5f * width + pad, label.cap_height_px + pad),
                               p + Eigen::Vector2f(0.5f * width + pad, 0.3f * label.cap_height_px));
  };
  const auto meets = [&](const Eigen::AlignedBox2f& box) {
    return std::any_of(placed_.begin(), placed_.end(),
                       [&](const Eigen::AlignedBox2f& b) { return b.intersects(box); });
  };
  while (meets(box_at(at + label.offset_px))) label.offset_px.y() -= pitch;
  placed_.push_back(box_at(at + label.offset_px));
}

}  // namespace vochart::scene3d
