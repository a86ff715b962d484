#include "support/paths.hpp"

namespace vochart::test {

const char* source_dir() { return VOCHART_SOURCE_DIR; }
const char* binary() { return VOCHART_BINARY; }
const char* build_dir() { return VOCHART_BUILD_DIR; }

}  // namespace vochart::test
