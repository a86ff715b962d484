#pragma once
// Rendering with kainjow-mustache, private to report/: a template that does not parse is an
// InputError naming it; every {{value}} goes through html_text (escaped, numbers kept with their
// units).

#include <kainjow/mustache.hpp>
#include <string>

#include "vochart/core/errors.hpp"
#include "vochart/report/html_text.hpp"

namespace vochart::report {

using Data = kainjow::mustache::data;

inline std::string render_template(const std::string& text, const Data& data, const char* name) {
  kainjow::mustache::mustache tmpl{text};
  if (!tmpl.is_valid())
    throw InputError(std::string("template ") + name + ": " + tmpl.error_message());
  tmpl.set_custom_escape([](const std::string& plain) { return html_text(plain); });
  std::string out = tmpl.render(data);
  if (!tmpl.is_valid())
    throw InputError(std::string("template ") + name + ": " + tmpl.error_message());
  return out;
}

/// A Mustache list from a range, each element turned into Data by `f`.
template <class Range, class F>
Data list_of(const Range& range, F f) {
  Data list{Data::type::list};
  for (const auto& x : range) list.push_back(f(x));
  return list;
}

}  // namespace vochart::report
