#pragma once
// A figure as the page templates show it, private to report/: the image, its caption and the
// anchor `id` of its <figure>; the template's full-size view of it is the anchor zoom-<id>
// (templates/style.css "full-size view": a :target overlay, no script).

#include <string>

#include "mustache.hpp"
#include "vochart/report/scenario_page.hpp"

namespace vochart::report {

Data figure_data(const Figure& figure, const std::string& id);

}  // namespace vochart::report
