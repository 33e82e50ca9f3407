#include "base/demand.h"

#include <string_view>

namespace formation::internal {

void ThrowDemandError(const char* condition, const char* file, int line, const char* names,
                      const std::string& values) {
  // Paths relative to the repository read better than the build machine's absolute ones.
  std::string_view where = file;
  constexpr std::string_view kSourceDir = FORMATION_SOURCE_DIR "/";
  if (where.starts_with(kSourceDir)) where.remove_prefix(kSourceDir.size());
  std::string message = std::string("FORMATION_DEMAND failed: ") + condition + " at " +
                        std::string(where) + ":" + std::to_string(line);
  if (*names != '\0') message += std::string(" [") + names + " = " + values + "]";
  throw DemandError(message);
}

}  // namespace formation::internal
