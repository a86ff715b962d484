#include "vochart/report/html_text.hpp"

#include <array>
#include <cctype>

namespace vochart::report {

namespace {

constexpr std::string_view kNoBreakSpace = "\xC2\xA0";
constexpr std::string_view kMinus = "\xE2\x88\x92";

constexpr std::array<std::string_view, 14> kUnits{"m", "km", "NM", "s",   "min", "h",  "kn",
                                                  "%", "°",  "R",  "m/s", "mm",  "px", "dpi"};

bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// The words around position `space` (a ' '), without the spaces.
std::string_view word_before(std::string_view text, std::size_t space) {
  std::size_t start = space;
  while (start > 0 && text[start - 1] != ' ') --start;
  return text.substr(start, space - start);
}
std::string_view word_after(std::string_view text, std::size_t space) {
  std::size_t end = space + 1;
  while (end < text.size() && text[end] != ' ') ++end;
  return text.substr(space + 1, end - space - 1);
}

bool ends_in_number(std::string_view word) { return !word.empty() && is_digit(word.back()); }

// "123", "−4", "-4", "(123", "(−4".
bool starts_a_number(std::string_view word) {
  if (!word.empty() && word.front() == '(') word.remove_prefix(1);
  if (word.substr(0, kMinus.size()) == kMinus) word.remove_prefix(kMinus.size());
  if (!word.empty() && word.front() == '-') word.remove_prefix(1);
  return !word.empty() && is_digit(word.front());
}

// A unit, perhaps closing a clause: "m", "s,", "m)", "R;", "s:".
bool is_unit_ending(std::string_view word) {
  while (!word.empty() &&
         std::string_view(",.;:)]!?\"'").find(word.back()) != std::string_view::npos)
    word.remove_suffix(1);
  return is_unit(word);
}

// A symbol before " = ": "t", "ψd", "R" (letters only, at most three characters' worth).
bool is_symbol(std::string_view word) {
  if (word.empty() || word.size() > 4) return false;
  for (char c : word) {
    if (is_digit(c) || c == '(' || c == ')' || c == ',' || c == '.') return false;
  }
  return true;
}

bool binds(std::string_view text, std::size_t space) {
  const std::string_view before = word_before(text, space), after = word_after(text, space);
  if (before.empty() || after.empty()) return false;
  if (ends_in_number(before) && (is_unit_ending(after) || after == "/")) return true;
  const std::size_t before_start = space - before.size();
  const std::string_view two_before =
      before_start >= 1 ? word_before(text, before_start - 1) : std::string_view();
  if (before == "/" && ends_in_number(two_before) && starts_a_number(after)) return true;
  if (is_unit(before) && ends_in_number(two_before) && starts_a_number(after)) return true;
  if (after == "=" && is_symbol(before)) return true;
  return before == "=" && is_symbol(two_before) && (starts_a_number(after) || is_symbol(after));
}

}  // namespace

bool is_unit(std::string_view word) {
  for (std::string_view unit : kUnits) {
    if (word == unit) return true;
  }
  return false;
}

std::string bind_units(std::string_view plain) {
  std::string out;
  out.reserve(plain.size() + 16);
  for (std::size_t i = 0; i < plain.size(); ++i) {
    if (plain[i] == ' ' && binds(plain, i)) {
      out += kNoBreakSpace;
    } else {
      out += plain[i];
    }
  }
  return out;
}

std::string markup_escaped(std::string_view text) {
  std::string out;
  out.reserve(text.size() + text.size() / 8);
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string html_text(std::string_view plain) { return markup_escaped(bind_units(plain)); }

}  // namespace vochart::report
