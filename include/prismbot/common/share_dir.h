// Where the package's installed files (config/, data/) are, found at run time
// so that a program works from the devel space and from an install alike:
// PRISMBOT_SHARE_DIR if set; else <prefix>/share/prismbot beside the running
// program (<prefix>/lib/prismbot/<program>) when it holds config/, as an
// install does; else the source tree the program was built from (a devel
// space, whose share folder holds only CMake files).
#pragma once

#include <string>

namespace prismbot {

std::string shareDir();
// The folder the running program is in (its siblings are the package's other
// programs and scripts, in a devel space and an install alike).
std::string programDir();

}  // namespace prismbot
