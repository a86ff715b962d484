#include "vochart/core/check.hpp"

namespace vochart {

void throw_precondition(const char* condition, const char* file, int line,
                        const std::string& detail) {
  throw PreconditionError(std::string("precondition failed: ") + condition + " (" + detail +
                          ") at " + file + ":" + std::to_string(line));
}

}  // namespace vochart
