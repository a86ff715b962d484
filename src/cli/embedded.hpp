#pragma once
// Files compiled into the binary at build time (cmake/embed_files.cmake).

#include <string_view>
#include <vector>

namespace vochart::cli {

struct EmbeddedFile {
  std::string_view name;
  std::string_view text;
};

/// The paper's scenarios, the embedded default of `vochart` with no arguments.
const std::vector<EmbeddedFile>& embedded_scenarios();

}  // namespace vochart::cli
