// A parameter declared once, beside the code that uses it: its SDF element, unit, default,
// valid range and a one-line doc. The world reader, `hydrolink info` and the parameter tables
// of docs/world-format.md (`hydrolink parameters`) all come from these declarations.
#pragma once

#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hydrolink {

// Closed or open interval a number must lie in; infinite bounds are allowed.
struct Range {
  double lo, hi;
  bool lo_open, hi_open;
  bool contains(double x) const;
  std::string text() const;      // for errors: "must be positive", "must be in (0, 1]", ...
  std::string interval() const;  // for tables: "> 0", "(0, 1]", "≥ 0", "any"
};
inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr Range kPositive{0, kInf, true, false};
inline constexpr Range kNonNegative{0, kInf, false, false};
inline constexpr Range kAnyNumber{-kInf, kInf, false, false};

struct Parameter {
  enum class Kind { number, integer, choice };
  std::string_view name;  // the SDF element
  std::string_view unit;  // as the file gives it ("m", "s", "%", "m/s"); empty: none
  double fallback;        // the default (a choice's: the index into choices()); NaN: required
                          // unless default_of is set
  Range range;            // numbers and integers
  std::string_view doc;   // one line
  Kind kind = Kind::number;
  std::vector<std::string_view> (*choices)() = nullptr;  // the valid names of a choice
  // A number whose default is another parameter's value in the same element (a fluid's
  // <boundary_viscosity> is its <viscosity> unless given).
  const Parameter *default_of = nullptr;

  bool required() const { return std::isnan(fallback) && default_of == nullptr; }
  std::string default_text() const;  // "0.005", "dfsph", "<viscosity>'s"; "" when required
  std::string valid_text() const;    // "> 0", "integer ≥ 1", "`dfsph`, `wcsph`"
};

using ParameterTable = std::span<const Parameter>;

// The values a world file gives for declared parameters; the others take their defaults.
// Choices are kept as the chosen name.
class ParameterValues {
 public:
  void set(std::string_view name, double value);
  void set(std::string_view name, std::string choice);
  bool given(const Parameter &p) const { return find(p.name) != nullptr; }
  double number(const Parameter &p) const;  // given, or the default (default_of's value)
  std::string choice(const Parameter &p) const;

 private:
  struct Value {
    std::string name;
    double number = 0.0;
    std::string choice;
  };
  const Value *find(std::string_view name) const;
  Value &slot(std::string_view name);
  std::vector<Value> values_;
};

// A number the way the tables write it: shortest round-trip form, exponents without padding
// ("1e-5", "0.005", "100").
std::string format_number(double x);

}  // namespace hydrolink
