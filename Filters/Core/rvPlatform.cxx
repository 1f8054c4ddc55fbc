// SPDX-License-Identifier: BSD-3-Clause
#include "rvPlatform.h"

#include <cstdlib>
#include <cstring>

namespace rv
{
bool WideKernelsEnabled()
{
  static const bool enabled = []()
  {
    const char* value = std::getenv("RIDGEVALLEY_PORTABLE");
    return !value || value[0] == '\0' || std::strcmp(value, "0") == 0;
  }();
  return enabled;
}
} // namespace rv
