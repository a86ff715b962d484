#include "vochart/model/target_motion.hpp"

#include "vochart/core/angles.hpp"

namespace vochart {

TargetMotion::TargetMotion(Eigen::Vector2d position_m, double course_deg, double speed_mps,
                           CourseNoise noise, std::uint64_t seed)
    : position_m_(std::move(position_m)),
      velocity_mps_(velocity_vector(speed_mps, course_deg)),
      nominal_course_deg_(course_deg),
      speed_mps_(speed_mps),
      noise_(noise),
      source_(seed) {}

void TargetMotion::draw_noise() {
  noise_deg_ = source_.normal(noise_.mean_deg, noise_.stddev_deg);
  velocity_mps_ = velocity_vector(speed_mps_, nominal_course_deg_ + noise_deg_);
}

double TargetMotion::course_deg() const { return wrap_360(nominal_course_deg_ + noise_deg_); }

}  // namespace vochart
