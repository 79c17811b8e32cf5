#include "prismbot/common/share_dir.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace prismbot {

std::string programDir() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(".") : exe.parent_path().string();
}

std::string shareDir() {
  if (const char* env = std::getenv("PRISMBOT_SHARE_DIR"); env && *env) return env;
  std::error_code ec;
  // <prefix>/lib/prismbot/<program> -> <prefix>/share/prismbot
  const std::filesystem::path installed =
      std::filesystem::path(programDir()).parent_path().parent_path() / "share" / "prismbot";
  if (std::filesystem::exists(installed / "config" / "plant_default.yaml", ec)) {
    return installed.string();
  }
  return PRISMBOT_SOURCE_DIR;
}

}  // namespace prismbot
