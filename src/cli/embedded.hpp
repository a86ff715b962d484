#pragma once
// Files compiled into the binary at build time (cmake/embed_files.cmake).

#include <string_view>
#include <vector>

namespace vochart::cli {

struct EmbeddedFile {
  std::string_view name;
  std::string_view text;
};

/// Every file of scenarios/ (the paper's and the Imazu set), sorted by path: the embedded
/// default of `vochart` with no arguments.
const std::vector<EmbeddedFile>& embedded_scenarios();

}  // namespace vochart::cli
