#pragma once
// Where the tests find the repository, the vochart binary and the build folder. Only paths.cpp is
// compiled with these locations, so no other test file depends on where the clone lives, and a
// compiler cache serves them to a new clone unchanged.

namespace vochart::test {

const char* source_dir();  ///< the repository's root
const char* binary();      ///< the vochart executable of this build
const char* build_dir();   ///< this build's folder

}  // namespace vochart::test
