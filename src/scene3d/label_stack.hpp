#pragma once
// Labels of the space-time view that would cover one another on the screen, stacked: each is
// moved up in small steps until it is clear of those placed before it.

#include <Eigen/Geometry>
#include <vector>

#include "vochart/scene3d/scene.hpp"

namespace vochart::scene3d {

class LabelStack {
 public:
  /// Labels on `scene`'s camera and image; the scene must outlive the stack.
  explicit LabelStack(const Scene& scene) : scene_(scene) {}

  /// Moves `label` (centred on its anchor) up until its box, with room for capitals,
  /// descenders and the halo, meets none placed before, and takes its place.
  void place(Label& label);

 private:
  const Scene& scene_;
  std::vector<Eigen::AlignedBox2f> placed_;
};

}  // namespace vochart::scene3d
