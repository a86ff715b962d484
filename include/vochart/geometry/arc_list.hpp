#pragma once
// The arcs of a course set, stored inline up to a few (a decision builds several sets per target
// and per control instant, nearly all of one or two arcs) and on the heap beyond that.

#include <algorithm>
#include <array>
#include <cstddef>
#include <initializer_list>
#include <span>
#include <vector>

namespace vochart {

/// A closed arc of courses: from `from_deg` clockwise through `width_deg` degrees.
/// A width of 360 is the whole circle; a width of 0 a single course.
struct CourseArc {
  double from_deg = 0.0;   ///< in [0, 360)
  double width_deg = 0.0;  ///< in [0, 360]

  /// The clockwise end, in [0, 360).
  double to_deg() const;
  /// Whether the course lies on the arc (ends included).
  bool contains(double course_deg) const;
  bool operator==(const CourseArc&) const = default;
};

/// A sequence of arcs with the operations course sets need; no allocation up to kInline arcs.
class ArcList {
 public:
  static constexpr std::size_t kInline = 4;

  ArcList() = default;
  ArcList(std::initializer_list<CourseArc> arcs) { append(arcs); }
  explicit ArcList(std::span<const CourseArc> arcs) { append(arcs); }

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  CourseArc* data() { return on_heap() ? heap_.data() : inline_.data(); }
  const CourseArc* data() const { return on_heap() ? heap_.data() : inline_.data(); }
  CourseArc* begin() { return data(); }
  CourseArc* end() { return data() + size_; }
  const CourseArc* begin() const { return data(); }
  const CourseArc* end() const { return data() + size_; }
  CourseArc& operator[](std::size_t i) { return data()[i]; }
  const CourseArc& operator[](std::size_t i) const { return data()[i]; }
  CourseArc& back() { return data()[size_ - 1]; }

  void push_back(const CourseArc& arc) {
    if (size_ < kInline) {
      inline_[size_++] = arc;
      return;
    }
    if (size_ == kInline) heap_.assign(inline_.begin(), inline_.end());
    heap_.push_back(arc);
    ++size_;
  }
  void append(std::span<const CourseArc> arcs) {
    for (const CourseArc& a : arcs) push_back(a);
  }
  /// Keeps the first n arcs (n ≤ size()).
  void truncate(std::size_t n) {
    if (on_heap() && n <= kInline) {
      std::copy_n(heap_.begin(), n, inline_.begin());
      heap_.clear();
    } else if (on_heap()) {
      heap_.resize(n);
    }
    size_ = n;
  }
  /// Drops the first n arcs (n ≤ size()).
  void drop_front(std::size_t n) {
    std::copy(begin() + n, end(), begin());
    truncate(size_ - n);
  }

  bool operator==(const ArcList& other) const {
    return std::equal(begin(), end(), other.begin(), other.end());
  }

 private:
  bool on_heap() const { return size_ > kInline; }

  std::array<CourseArc, kInline> inline_{};
  std::vector<CourseArc> heap_;  ///< every arc, once there are more than kInline
  std::size_t size_ = 0;
};

}  // namespace vochart
