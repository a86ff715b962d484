#include "vochart/report/time_text.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <cstdlib>

namespace vochart::report {

namespace {

constexpr std::string_view kMinus = "\xE2\x88\x92";  // U+2212, the typographic minus

bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
bool is_word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; }

}  // namespace

std::string time_text(double t_s) {
  if (!std::isfinite(t_s)) return "–";
  const double magnitude_s = std::fabs(t_s);
  // Beyond any run (and beyond exact integers in a double): no clock, just seconds.
  if (magnitude_s >= 1e12) return fmt::format("{:.3g} s", t_s);
  const long long tenths = std::llround(magnitude_s * 10.0);
  const long long whole = std::llround(magnitude_s);
  const std::string_view sign = whole == 0 && tenths == 0 ? "" : t_s < 0 ? kMinus : "";
  if (tenths < 100 && tenths % 10 != 0)
    return fmt::format("{}{}.{} s", sign, tenths / 10, tenths % 10);
  if (whole < 60) return fmt::format("{}{} s", sign, whole);
  const long long h = whole / 3600, min = whole / 60 % 60, s = whole % 60;
  const std::string clock = h > 0 ? fmt::format("{} h {:02d} min {:02d} s", h, min, s)
                                  : fmt::format("{} min {:02d} s", min, s);
  return fmt::format("{}{} ({}{} s)", sign, clock, sign, whole);
}

std::string with_time_text(std::string_view sentence) {
  std::string out;
  std::size_t copied = 0;
  for (std::size_t i = 0; i < sentence.size(); ++i) {
    // A number starts at a digit (or a minus before one) that does not continue a word.
    const bool ascii_minus = sentence[i] == '-';
    const bool unicode_minus = sentence.substr(i, kMinus.size()) == kMinus;
    const std::size_t sign_len = ascii_minus ? 1 : unicode_minus ? kMinus.size() : 0;
    if (i + sign_len >= sentence.size() || !is_digit(sentence[i + sign_len])) continue;
    if (i > 0 && (is_word_char(sentence[i - 1]) || sentence[i - 1] == '.')) continue;
    std::size_t end = i + sign_len;
    while (end < sentence.size() && is_digit(sentence[end])) ++end;
    if (end + 1 < sentence.size() && sentence[end] == '.' && is_digit(sentence[end + 1])) {
      ++end;
      while (end < sentence.size() && is_digit(sentence[end])) ++end;
    }
    // … followed by " s" that ends a word.
    const bool seconds = sentence.substr(end, 2) == " s" &&
                         (end + 2 == sentence.size() || !is_word_char(sentence[end + 2]));
    if (!seconds) {
      i = end - 1;
      continue;
    }
    const double value = std::strtod(
        std::string(sentence.substr(i + sign_len, end - i - sign_len)).c_str(), nullptr);
    out.append(sentence.substr(copied, i - copied));
    out += time_text(sign_len > 0 ? -value : value);
    copied = end + 2;
    i = copied - 1;
  }
  out.append(sentence.substr(copied));
  return out;
}

}  // namespace vochart::report
