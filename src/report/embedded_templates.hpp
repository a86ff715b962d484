#pragma once
// The files of templates/, compiled in (cmake/embed_files.cmake).

#include <string_view>
#include <vector>

namespace vochart::report {

struct EmbeddedFile {
  std::string_view name;
  std::string_view text;
};

const std::vector<EmbeddedFile>& embedded_templates();

}  // namespace vochart::report
