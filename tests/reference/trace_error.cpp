// Relative L2 error of a sampled trace against a reference sampled at the same times, over a window:
// the error figure of the Lamb checks (sqrt(sum (num - ref)^2) / sqrt(sum ref^2)).
#include <cmath>
#include <string>

#include "roadvib/common/error.hpp"
#include "roadvib/reference/lamb.hpp"

namespace roadvib::reference {

double relative_l2_error(const std::vector<double>& t_s, const std::vector<double>& numerical,
                         const std::vector<double>& reference, double t_begin_s, double t_end_s) {
  require(numerical.size() == t_s.size(), "numerical",
          "has " + std::to_string(numerical.size()) + " samples, times have " +
              std::to_string(t_s.size()));
  require(reference.size() == t_s.size(), "reference",
          "has " + std::to_string(reference.size()) + " samples, times have " +
              std::to_string(t_s.size()));
  require(t_end_s > t_begin_s, "t_end_s", "window end must follow its beginning");
  double num = 0.0, den = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < t_s.size(); ++i) {
    if (t_s[i] < t_begin_s || t_s[i] > t_end_s) continue;
    const double d = numerical[i] - reference[i];
    num += d * d;
    den += reference[i] * reference[i];
    ++count;
  }
  require(count > 0, "t_begin_s", "no samples inside the window");
  require(den > 0.0, "reference", "is zero throughout the window");
  return std::sqrt(num / den);
}

}  // namespace roadvib::reference
