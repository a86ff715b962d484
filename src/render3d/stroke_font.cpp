#include "stroke_font.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <string>

namespace vochart::render3d {
namespace {

// Path language: "M x y" starts a stroke, "L x y" extends it, "A cx cy rx ry from to" adds an
// elliptic arc (degrees, counter-clockwise when to > from) to the current stroke, "B" breaks.
struct Glyph {
  char code;
  const char* path;
};

constexpr Glyph kGlyphs[] = {
    {'0', "A 3 5 3 5 0 360"},
    {'1', "M 1 8 L 3.2 10 L 3.2 0"},
    {'2', "A 3 7 3 3 150 -40 L 0 0 L 6 0"},
    {'3', "A 3 7.6 2.7 2.4 150 -90 A 3 2.6 3 2.6 90 -150"},
    {'4', "M 4.5 0 L 4.5 10 L 0 3 L 6.2 3"},
    {'5', "M 5.5 10 L 1 10 L 0.6 5.6 A 3 3.3 3 3.3 130 -150"},
    {'6', "A 5.5 3 5.5 7 95 180 B A 3 3 3 3 0 360"},
    {'7', "M 0 10 L 6 10 L 2 0"},
    {'8', "A 3 7.6 2.6 2.4 0 360 B A 3 2.6 3 2.6 0 360"},
    {'9', "A 3 7 3 3 0 360 B A 0.5 7 5.5 7 -85 0"},
    {'A', "M 0 0 L 3.2 10 L 6.4 0 M 1.1 3.4 L 5.3 3.4"},
    {'B',
     "M 0 0 L 0 10 L 3.4 10 A 3.4 7.6 2.4 2.4 90 -90 L 0 5.2 M 3.6 5.2 A 3.6 2.6 2.6 2.6 90 -90 L "
     "0 0"},
    {'C', "A 3.3 5 3.3 5 45 315"},
    {'D', "M 0 0 L 0 10 L 2.6 10 A 2.6 5 3.6 5 90 -90 L 0 0"},
    {'E', "M 5.4 10 L 0 10 L 0 0 L 5.4 0 M 0 5.1 L 4.2 5.1"},
    {'F', "M 5.4 10 L 0 10 L 0 0 M 0 5.1 L 4.2 5.1"},
    {'G', "A 3.3 5 3.3 5 45 315 L 5.8 4.4 L 3.6 4.4"},
    {'H', "M 0 0 L 0 10 M 6 0 L 6 10 M 0 5.1 L 6 5.1"},
    {'I', "M 0 0 L 0 10"},
    {'J', "M 4.4 10 L 4.4 2.6 A 2.2 2.6 2.2 2.6 0 -170"},
    {'K', "M 0 0 L 0 10 M 5.8 10 L 0 3.6 M 2.1 5.9 L 6 0"},
    {'L', "M 0 10 L 0 0 L 5.2 0"},
    {'M', "M 0 0 L 0 10 L 3.6 1.5 L 7.2 10 L 7.2 0"},
    {'N', "M 0 0 L 0 10 L 6 0 L 6 10"},
    {'O', "A 3.4 5 3.4 5 0 360"},
    {'P', "M 0 0 L 0 10 L 3.4 10 A 3.4 7.4 2.6 2.6 90 -90 L 0 4.8"},
    {'Q', "A 3.4 5 3.4 5 0 360 M 4 2.2 L 6.8 -0.6"},
    {'R', "M 0 0 L 0 10 L 3.4 10 A 3.4 7.4 2.6 2.6 90 -90 L 0 4.8 M 3.2 4.8 L 6 0"},
    {'S', "A 3 7.55 2.8 2.45 30 270 A 3 2.55 3 2.55 90 -150"},
    {'T', "M 0 10 L 6.4 10 M 3.2 10 L 3.2 0"},
    {'U', "M 0 10 L 0 3.1 A 3 3.1 3 3.1 180 360 L 6 10"},
    {'V', "M 0 10 L 3.2 0 L 6.4 10"},
    {'W', "M 0 10 L 2.2 0 L 4.3 8 L 6.4 0 L 8.6 10"},
    {'X', "M 0 10 L 6 0 M 0 0 L 6 10"},
    {'Y', "M 0 10 L 3.2 5 L 6.4 10 M 3.2 5 L 3.2 0"},
    {'Z', "M 0 10 L 6 10 L 0 0 L 6 0"},
    {'a', "A 2.7 3.5 2.7 3.5 0 360 M 5.4 7 L 5.4 0"},
    {'b', "M 0 10 L 0 0 B A 2.7 3.5 2.7 3.5 0 360"},
    {'c', "A 2.9 3.5 2.9 3.5 45 315"},
    {'d', "M 5.4 10 L 5.4 0 B A 2.7 3.5 2.7 3.5 0 360"},
    {'e', "M 0 3.5 L 5.6 3.5 A 2.8 3.5 2.8 3.5 0 315"},
    {'f', "M 4.3 9.8 A 3.5 8.3 1.5 1.7 60 180 L 2 0 M 0.3 7 L 4 7"},
    {'g', "A 2.7 3.5 2.7 3.5 0 360 M 5.4 7 L 5.4 -0.5 A 2.7 -0.5 2.7 2.5 0 -160"},
    {'h', "M 0 10 L 0 0 M 0 4.3 A 2.7 4.3 2.7 2.7 180 0 L 5.4 0"},
    {'i', "M 0 7 L 0 0 M 0 9.3 L 0 9.9"},
    {'j', "M 1.6 7 L 1.6 -1.5 A 0.1 -1.5 1.5 1.5 0 -120 M 1.6 9.3 L 1.6 9.9"},
    {'k', "M 0 10 L 0 0 M 5 7 L 0 2.5 M 1.8 4 L 5.2 0"},
    {'l', "M 0 10 L 0 0"},
    {'m', "M 0 7 L 0 0 M 0 5 A 2 5 2 2 180 0 L 4 0 M 4 5 A 6 5 2 2 180 0 L 8 0"},
    {'n', "M 0 7 L 0 0 M 0 4.3 A 2.7 4.3 2.7 2.7 180 0 L 5.4 0"},
    {'o', "A 2.8 3.5 2.8 3.5 0 360"},
    {'p', "M 0 7 L 0 -3 B A 2.7 3.5 2.7 3.5 0 360"},
    {'q', "M 5.4 7 L 5.4 -3 B A 2.7 3.5 2.7 3.5 0 360"},
    {'r', "M 0 7 L 0 0 M 0 4 A 3 4 3 3 180 65"},
    {'s', "A 2.5 5.3 2.3 1.7 20 270 A 2.5 1.75 2.6 1.75 90 -150"},
    {'t', "M 1.6 9.5 L 1.6 1.5 A 3.1 1.5 1.5 1.5 180 290 M 0 7 L 3.8 7"},
    {'u', "M 0 7 L 0 2.7 A 2.7 2.7 2.7 2.7 180 360 M 5.4 7 L 5.4 0"},
    {'v', "M 0 7 L 2.7 0 L 5.4 7"},
    {'w', "M 0 7 L 1.8 0 L 3.6 5.5 L 5.4 0 L 7.2 7"},
    {'x', "M 0 7 L 5.2 0 M 0 0 L 5.2 7"},
    {'y', "M 0 7 L 2.8 0 M 5.6 7 L 1.8 -3"},
    {'z', "M 0 7 L 5 7 L 0 0 L 5 0"},
    {'(', "A 3.2 4.5 2.8 6.5 125 235"},
    {')', "A -0.2 4.5 2.8 6.5 55 -55"},
    {'[', "M 2 11 L 0 11 L 0 -2 L 2 -2"},
    {']', "M 0 11 L 2 11 L 2 -2 L 0 -2"},
    {'.', "M 0 0 L 0 0.3"},
    {',', "M 0.6 0.4 L 0 -1.6"},
    {':', "M 0 0 L 0 0.3 M 0 6.7 L 0 7"},
    {'-', "M 0 4 L 3.6 4"},
    {'+', "M 0 4 L 5 4 M 2.5 1.5 L 2.5 6.5"},
    {'=', "M 0 5.3 L 5 5.3 M 0 2.7 L 5 2.7"},
    {'/', "M 0 -1 L 4 10.5"},
    {'\'', "M 0 10 L 0 7.5"},
    {'%', "A 1.5 8.3 1.5 1.7 0 360 B A 5.5 1.7 1.5 1.7 0 360 M 0.5 0 L 6.5 10"},
};

constexpr float kGap = 2.0f;  // between glyphs, font units
constexpr float kSpaceAdvance = 4.5f;
constexpr float kCapHeight = 10.0f;

const char* find_path(char code) {
  for (const auto& glyph : kGlyphs) {
    if (glyph.code == code) return glyph.path;
  }
  // Upper case stands in for a missing lower-case letter; anything else becomes a box.
  if (code >= 'a' && code <= 'z') return find_path(static_cast<char>(code - 'a' + 'A'));
  return "M 0 0 L 5 0 L 5 10 L 0 10 L 0 0";
}

std::vector<Stroke> parse(const char* path) {
  std::vector<Stroke> strokes;
  const char* p = path;
  auto number = [&p]() {
    char* end = nullptr;
    const float value = std::strtof(p, &end);
    p = end;
    return value;
  };
  while (*p != '\0') {
    const char op = *p++;
    if (op == ' ') continue;
    if (op == 'M') {
      const float x = number(), y = number();
      strokes.push_back({{x, y}});
    } else if (op == 'L') {
      const float x = number(), y = number();
      strokes.back().push_back({x, y});
    } else if (op == 'A') {
      const float cx = number(), cy = number(), rx = number(), ry = number(), from = number(),
                  to = number();
      if (strokes.empty()) strokes.emplace_back();
      const int pieces = std::max(4, static_cast<int>(std::abs(to - from) / 10.0f));
      for (int i = 0; i <= pieces; ++i) {
        const float a = (from + (to - from) * static_cast<float>(i) / static_cast<float>(pieces)) *
                        std::numbers::pi_v<float> / 180.0f;
        strokes.back().push_back({cx + rx * std::cos(a), cy + ry * std::sin(a)});
      }
    } else if (op == 'B') {
      strokes.emplace_back();
    }
  }
  std::erase_if(strokes, [](const Stroke& s) { return s.empty(); });
  return strokes;
}

float glyph_extent(const std::vector<Stroke>& strokes) {
  float max_x = 0.0f;
  for (const auto& s : strokes) {
    for (const auto& q : s) max_x = std::max(max_x, q.x());
  }
  return max_x;
}

}  // namespace

std::vector<Stroke> layout_text(std::string_view text, float cap_height_px) {
  const float scale = cap_height_px / kCapHeight;
  std::vector<Stroke> out;
  float pen_x = 0.0f;
  for (const char c : text) {
    if (c == ' ') {
      pen_x += kSpaceAdvance;
      continue;
    }
    std::vector<Stroke> glyph = parse(find_path(c));
    const float advance = glyph_extent(glyph) + kGap;
    for (auto& stroke : glyph) {
      for (auto& q : stroke) q = Eigen::Vector2f((pen_x + q.x()) * scale, -q.y() * scale);
      out.push_back(std::move(stroke));
    }
    pen_x += advance;
  }
  return out;
}

float text_width(std::string_view text, float cap_height_px) {
  const float scale = cap_height_px / kCapHeight;
  float pen_x = 0.0f;
  for (const char c : text) {
    pen_x += c == ' ' ? kSpaceAdvance : glyph_extent(parse(find_path(c))) + kGap;
  }
  return std::max(0.0f, pen_x - kGap) * scale;
}

float stroke_width_px(float cap_height_px) { return std::max(1.0f, 0.11f * cap_height_px); }

}  // namespace vochart::render3d
