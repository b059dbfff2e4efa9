// Reading the vehicle step's contact_forces.csv: per-wheel or per-axle columns detected from the column
// names, strictly increasing times, finite values; every error names the file, the column and (for values)
// the line. Per-axle histories become two wheels each at -+track/2.
#include "roadvib/sem/contact_forces.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <fmt/format.h>

#include "roadvib/common/csv.hpp"
#include "roadvib/common/error.hpp"

namespace roadvib::sem {

namespace {

/// Number i when `name` is PREFIX{i}SUFFIX with i a positive decimal integer, else 0.
std::size_t column_number(const std::string& name, const std::string& prefix, const std::string& suffix) {
  if (name.size() <= prefix.size() + suffix.size() || name.rfind(prefix, 0) != 0 ||
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
    return 0;
  const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  if (digits.size() > 6 || !std::all_of(digits.begin(), digits.end(), [](unsigned char c) { return std::isdigit(c); }))
    return 0;
  return std::size_t(std::stoul(digits));
}

struct ColumnName {
  const char* prefix;
  const char* suffix;
};

/// The columns every axle / wheel must have, in the order of their destinations.
const ColumnName kAxleColumns[] = {{"x_axle", "_m"}, {"F_static_axle", "_N"}, {"F_dynamic_axle", "_N"}, {"F_axle", "_N"}};
const ColumnName kAxleExtra[] = {{"Fx_axle", "_N"}, {"contact_axle", ""}};
const ColumnName kWheelColumns[] = {
    {"x_wheel", "_m"}, {"y_wheel", "_m"}, {"F_static_wheel", "_N"}, {"F_dynamic_wheel", "_N"}, {"F_wheel", "_N"}};
const ColumnName kWheelExtra[] = {{"Fx_wheel", "_N"}, {"Fy_wheel", "_N"}, {"contact_wheel", ""}};

/// The highest number that any column of the given families mentions (0: none).
template <std::size_t A, std::size_t B>
std::size_t highest_number(const Table& t, const ColumnName (&required)[A], const ColumnName (&extra)[B]) {
  std::size_t n = 0;
  for (const auto& c : t.columns) {
    for (const auto& pc : required) n = std::max(n, column_number(c, pc.prefix, pc.suffix));
    for (const auto& pc : extra) n = std::max(n, column_number(c, pc.prefix, pc.suffix));
  }
  return n;
}

/// Index of column `name`; InputError naming it, the `what` (e.g. "axle 2 (of 3)") and `needs` otherwise.
std::size_t required_column(const Table& t, const std::string& name, const std::string& what, const std::string& needs,
                            const std::string& fname) {
  const auto it = std::find(t.columns.begin(), t.columns.end(), name);
  if (it == t.columns.end())
    throw InputError(name, fmt::format("missing column: the file has columns of {}, which needs {}", what, needs), fname);
  return std::size_t(it - t.columns.begin());
}

/// The checks every layout shares: at least two rows, finite values in the `used` columns, strictly
/// increasing t_s (column `ct`).
void check_rows(const Table& t, std::size_t ct, const std::vector<std::size_t>& used, const std::string& fname) {
  if (t.rows() < 2)
    throw InputError("t_s", fmt::format("needs at least two rows (a force history), found {}", t.rows()), fname,
                     t.rows() ? t.line_of(0) : 0);
  for (std::size_t c : used)
    for (std::size_t r = 0; r < t.rows(); ++r)
      if (!std::isfinite(t.data[c][r]))
        throw InputError(t.columns[c], fmt::format("value {:g} is not finite", t.data[c][r]), fname, t.line_of(r));
  const auto& time = t.data[ct];
  for (std::size_t r = 1; r < t.rows(); ++r)
    if (!(time[r] > time[r - 1]))
      throw InputError("t_s",
                       fmt::format("times must increase strictly: t = {:.10g} s follows t = {:.10g} s", time[r],
                                   time[r - 1]),
                       fname, t.line_of(r));
}

/// Columns PREFIX{i}SUFFIX of `family` for number i ("axle" or "wheel" `noun`, of n): copied into the histories
/// `dest` gives in the family's order, their indices appended to `used`; a missing one is an InputError
/// naming it and every column number i needs.
template <std::size_t K>
void read_numbered(const Table& t, std::size_t i, std::size_t n, const char* noun, const ColumnName (&family)[K],
                   const std::array<std::vector<double>*, K>& dest, std::vector<std::size_t>& used,
                   const std::string& fname) {
  std::array<std::string, K> names;
  std::string needs;
  for (std::size_t k = 0; k < K; ++k) {
    names[k] = fmt::format("{}{}{}", family[k].prefix, i, family[k].suffix);
    needs += (k == 0 ? "" : k + 1 == K ? " and " : ", ") + names[k];
  }
  const std::string what = fmt::format("{} {} (of {})", noun, i, n);
  for (std::size_t k = 0; k < K; ++k) {
    const std::size_t c = required_column(t, names[k], what, needs, fname);
    used.push_back(c);
    *dest[k] = t.data[c];
  }
}

AxleForces axles_of(const Table& t, const std::string& fname) {
  AxleForces out;
  out.source = fname;
  out.row_lines = t.row_lines;
  const std::size_t n = highest_number(t, kAxleColumns, kAxleExtra);
  if (n == 0)
    throw InputError("x_axle1_m",
                     "no axle or wheel columns: expected t_s, then per wheel j = 1, 2, ... x_wheel{j}_m, y_wheel{j}_m, "
                     "F_static_wheel{j}_N, F_dynamic_wheel{j}_N, F_wheel{j}_N, or per axle i = 1, 2, ... x_axle{i}_m, "
                     "F_static_axle{i}_N, F_dynamic_axle{i}_N, F_axle{i}_N (the contact_forces.csv of truck_over_bump)",
                     fname);
  const std::size_t ct = t.column("t_s", fname);
  std::vector<std::size_t> used{ct};  // column indices whose values must be finite
  out.axles.resize(n);
  for (std::size_t i = 1; i <= n; ++i) {
    auto& a = out.axles[i - 1];
    read_numbered(t, i, n, "axle", kAxleColumns, {&a.x_m, &a.F_static_N, &a.F_dynamic_N, &a.F_N}, used, fname);
  }
  check_rows(t, ct, used, fname);
  out.t_s = t.data[ct];
  return out;
}

WheelForces wheels_of(const Table& t, std::size_t n, const std::string& fname) {
  WheelForces out;
  out.source = fname;
  out.row_lines = t.row_lines;
  out.per_wheel = true;
  const std::size_t ct = t.column("t_s", fname);
  std::vector<std::size_t> used{ct};
  out.wheels.resize(n);
  for (std::size_t j = 1; j <= n; ++j) {
    auto& w = out.wheels[j - 1];
    read_numbered(t, j, n, "wheel", kWheelColumns, {&w.x_m, &w.y_m, &w.F_static_N, &w.F_dynamic_N, &w.F_N}, used,
                  fname);
  }
  check_rows(t, ct, used, fname);
  out.t_s = t.data[ct];
  return out;
}

}  // namespace

AxleForces read_contact_forces(const std::filesystem::path& file) { return axles_of(read_csv(file), file.string()); }

WheelForces read_wheel_forces(const std::filesystem::path& file, double track_width_m) {
  const std::string fname = file.string();
  const Table t = read_csv(file);
  if (const std::size_t n = highest_number(t, kWheelColumns, kWheelExtra)) return wheels_of(t, n, fname);
  return wheels_from_axles(axles_of(t, fname), track_width_m);
}

WheelForces wheels_from_axles(const AxleForces& a, double track_width_m) {
  WheelForces out;
  out.source = a.source;
  out.t_s = a.t_s;
  out.row_lines = a.row_lines;
  out.per_wheel = false;
  out.track_width_m = track_width_m;
  for (std::size_t i = 0; i < a.n_axles(); ++i) {
    const auto& ax = a.axles[i];
    for (const double side : {-0.5, 0.5}) {
      WheelForceHistory w;
      w.axle = i + 1;
      w.x_m = ax.x_m;
      w.y_m.assign(ax.x_m.size(), side * track_width_m);
      // Halving is exact in binary floating point: the wheels' forces interpolate to exactly half the axle's.
      for (double f : ax.F_static_N) w.F_static_N.push_back(0.5 * f);
      for (double f : ax.F_dynamic_N) w.F_dynamic_N.push_back(0.5 * f);
      for (double f : ax.F_N) w.F_N.push_back(0.5 * f);
      out.wheels.push_back(std::move(w));
    }
  }
  return out;
}

}  // namespace roadvib::sem
