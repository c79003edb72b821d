#include "hydrolink/parameter.hpp"

#include <fmt/format.h>

#include <regex>
#include <sstream>

namespace hydrolink {

bool Range::contains(double x) const {
  const bool above = lo_open ? x > lo : x >= lo;
  const bool below = hi_open ? x < hi : x <= hi;
  return above && below;
}

std::string Range::text() const {
  std::ostringstream s;
  if (hi == kInf) {
    if (lo == -kInf) return "must be a number";
    if (lo == 0) return lo_open ? "must be positive" : "must be >= 0";
    s << "must be " << (lo_open ? "> " : ">= ") << lo;
    return s.str();
  }
  s << "must be in " << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]");
  return s.str();
}

std::string Range::interval() const {
  if (hi == kInf) {
    if (lo == -kInf) return "any";
    return fmt::format("{} {}", lo_open ? ">" : "≥", format_number(lo));
  }
  return fmt::format("{}{}, {}{}", lo_open ? "(" : "[", format_number(lo), format_number(hi),
                     hi_open ? ")" : "]");
}

std::string Parameter::default_text() const {
  if (required()) return "";
  if (default_of) return fmt::format("<{}>'s", default_of->name);
  if (kind == Kind::choice) return std::string(choices()[static_cast<std::size_t>(fallback)]);
  return format_number(fallback);
}

std::string Parameter::valid_text() const {
  switch (kind) {
    case Kind::choice: {
      std::string out;
      for (const std::string_view c : choices()) out += (out.empty() ? "`" : ", `") + std::string(c) + "`";
      return out;
    }
    case Kind::integer:
      return "integer " + range.interval();
    case Kind::number:
      break;
  }
  return range.interval();
}

const ParameterValues::Value *ParameterValues::find(std::string_view name) const {
  for (const Value &v : values_)
    if (v.name == name) return &v;
  return nullptr;
}

ParameterValues::Value &ParameterValues::slot(std::string_view name) {
  for (Value &v : values_)
    if (v.name == name) return v;
  return values_.emplace_back(Value{std::string(name)});
}

void ParameterValues::set(std::string_view name, double value) { slot(name).number = value; }

void ParameterValues::set(std::string_view name, std::string choice) {
  slot(name).choice = std::move(choice);
}

double ParameterValues::number(const Parameter &p) const {
  if (const Value *v = find(p.name)) return v->number;
  return p.default_of ? number(*p.default_of) : p.fallback;
}

std::string ParameterValues::choice(const Parameter &p) const {
  const Value *v = find(p.name);
  return v ? v->choice : p.default_text();
}

std::string format_number(double x) {
  // fmt's shortest form writes 1e-05; the tables and docs write 1e-5.
  return std::regex_replace(fmt::format("{}", x), std::regex("e([+-])0*([1-9])"), "e$1$2");
}

}  // namespace hydrolink
