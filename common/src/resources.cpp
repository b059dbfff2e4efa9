// Peak resident memory from /proc/self/status (see resources.hpp).
#include "roadvib/common/resources.hpp"

#include <fstream>
#include <string>

namespace roadvib {

double peak_rss_mb() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;  // "VmHWM:   1234 kB"
  return 0;
}

}  // namespace roadvib
