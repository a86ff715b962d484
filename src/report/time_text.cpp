#include "vochart/report/time_text.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>

namespace vochart::report {

namespace {

constexpr std::string_view kMinus = "\xE2\x88\x92";  // U+2212, the typographic minus

bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
bool is_word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; }

}  // namespace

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
