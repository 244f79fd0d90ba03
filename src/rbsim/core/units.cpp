#include "rbsim/core/units.hpp"

#include <charconv>
#include <cmath>
#include <map>
#include <stdexcept>

#include "rbsim/core/constants.hpp"

namespace rbsim::units {

namespace {
constexpr int max_exponent = 12; ///< of a unit after '^', and of every base dimension in a parsed unit

int checked_exponent(long long e) {
  if (e < -max_exponent || e > max_exponent)
    throw std::invalid_argument("the unit's powers exceed " + std::to_string(max_exponent));
  return static_cast<int>(e);
}
} // namespace

Dimension operator*(const Dimension& a, const Dimension& b) {
  Dimension r;
  for (std::size_t i = 0; i < r.exponent.size(); ++i)
    r.exponent[i] = checked_exponent(static_cast<long long>(a.exponent[i]) + b.exponent[i]);
  return r;
}

Dimension pow(const Dimension& a, int n) {
  Dimension r;
  for (std::size_t i = 0; i < r.exponent.size(); ++i)
    r.exponent[i] = checked_exponent(static_cast<long long>(a.exponent[i]) * n);
  return r;
}

std::string Dimension::to_string() const {
  static constexpr std::array<const char*, 5> names{"m", "kg", "s", "K", "rad"};
  std::string out;
  for (std::size_t i = 0; i < exponent.size(); ++i) {
    if (exponent[i] == 0) continue;
    if (!out.empty()) out += "*";
    out += names[i];
    if (exponent[i] != 1) out += "^" + std::to_string(exponent[i]);
  }
  return out.empty() ? "dimensionless" : out;
}

std::string describe(const Dimension& d) {
  static const std::pair<Dimension, const char*> known[] = {
      {dim::none, "dimensionless"},
      {dim::length, "length"},
      {dim::mass, "mass"},
      {dim::time, "time"},
      {dim::temperature, "temperature"},
      {dim::angle, "angle"},
      {dim::force, "force"},
      {dim::moment, "moment"},
      {dim::pressure, "pressure"},
      {dim::angular_speed, "rotational speed"},
      {dim::volume_flow, "volume flow rate"},
      {dim::kinematic_viscosity, "kinematic viscosity"},
      {dim::dynamic_viscosity, "dynamic viscosity"},
      {dim::density, "density"},
      {dim::inverse_pressure, "pressure-viscosity coefficient (1/pressure)"},
      {dim::thermal_conductivity, "thermal conductivity"},
      {dim::specific_heat, "specific heat capacity"},
      {dim::inverse_temperature, "1/temperature"},
      {dim::thermal_resistance, "thermal resistance"},
      {dim::heat_capacity, "heat capacity"},
      {dim::volume, "volume"},
  };
  for (const auto& [k, name] : known)
    if (k == d) return name;
  return d.to_string();
}

namespace {

struct Atom {
  double factor;
  Dimension dimension;
  double offset = 0.0; // only absolute temperature units
};

const std::map<std::string, Atom, std::less<>>& atoms() {
  using namespace dim;
  constexpr double pi = constants::pi;
  static const std::map<std::string, Atom, std::less<>> table = {
      // length
      {"m", {1.0, length}},
      {"cm", {1e-2, length}},
      {"mm", {1e-3, length}},
      {"um", {1e-6, length}},
      {"\xC2\xB5m", {1e-6, length}}, // µm (micro sign)
      {"\xCE\xBCm", {1e-6, length}}, // μm (Greek mu)
      {"nm", {1e-9, length}},
      {"in", {0.0254, length}},
      // mass
      {"kg", {1.0, mass}},
      {"g", {1e-3, mass}},
      // time
      {"s", {1.0, time}},
      {"ms", {1e-3, time}},
      {"min", {60.0, time}},
      {"h", {3600.0, time}},
      // angle
      {"rad", {1.0, angle}},
      {"mrad", {1e-3, angle}}, // misalignments
      {"deg", {pi / 180.0, angle}},
      {"arcmin", {pi / 10800.0, angle}},
      {"rev", {2.0 * pi, angle}},
      {"r", {2.0 * pi, angle}},
      // rotational speed
      {"rpm", {2.0 * pi / 60.0, angular_speed}},
      // force
      {"N", {1.0, force}},
      {"kN", {1e3, force}},
      {"MN", {1e6, force}},
      {"lbf", {4.4482216152605, force}},
      // pressure
      {"Pa", {1.0, pressure}},
      {"kPa", {1e3, pressure}},
      {"MPa", {1e6, pressure}},
      {"GPa", {1e9, pressure}},
      {"bar", {1e5, pressure}},
      {"psi", {6894.757293168, pressure}},
      // energy, power
      {"J", {1.0, moment}},
      {"W", {1.0, Dimension{{2, 1, -3, 0, 0}}}},
      {"kW", {1e3, Dimension{{2, 1, -3, 0, 0}}}},
      // volume
      {"L", {1e-3, Dimension{{3, 0, 0, 0, 0}}}},
      {"l", {1e-3, Dimension{{3, 0, 0, 0, 0}}}},
      {"mL", {1e-6, Dimension{{3, 0, 0, 0, 0}}}},
      // viscosity
      {"cSt", {1e-6, kinematic_viscosity}},
      {"cP", {1e-3, dynamic_viscosity}},
      // temperature: K is a scale; degC and degF alone are absolute temperatures
      {"K", {1.0, temperature}},
      {"degC", {1.0, temperature, constants::zero_celsius_K}},
      {"\xC2\xB0"
       "C",
       {1.0, temperature, constants::zero_celsius_K}},
      {"degF", {5.0 / 9.0, temperature, 459.67 * 5.0 / 9.0}},
  };
  return table;
}

class UnitParser {
public:
  explicit UnitParser(std::string_view text) : text_(text) {}

  UnitScale parse() {
    UnitScale result = expression();
    skip_spaces();
    if (pos_ != text_.size())
      throw std::invalid_argument("unexpected '" + std::string(text_.substr(pos_)) + "' in unit");
    return result;
  }

  [[nodiscard]] bool single_atom() const { return atom_count_ == 1 && !composed_; }
  [[nodiscard]] double single_offset() const { return last_offset_; }

private:
  void skip_spaces() {
    while (pos_ < text_.size() && text_[pos_] == ' ') ++pos_;
  }

  UnitScale expression() {
    UnitScale acc = term();
    for (;;) {
      skip_spaces();
      if (pos_ >= text_.size()) break;
      const char op = text_[pos_];
      if (op != '*' && op != '/' && op != '.') break;
      ++pos_;
      composed_ = true;
      UnitScale rhs = term();
      if (op == '/') {
        acc.factor /= rhs.factor;
        acc.dimension = acc.dimension * pow(rhs.dimension, -1);
      } else {
        acc.factor *= rhs.factor;
        acc.dimension = acc.dimension * rhs.dimension;
      }
    }
    return acc;
  }

  UnitScale term() {
    skip_spaces();
    UnitScale base;
    if (pos_ < text_.size() && text_[pos_] == '(') {
      ++pos_;
      composed_ = true;
      base = expression();
      skip_spaces();
      if (pos_ >= text_.size() || text_[pos_] != ')') throw std::invalid_argument("missing ')' in unit");
      ++pos_;
    } else {
      base = atom();
    }
    skip_spaces();
    if (pos_ < text_.size() && text_[pos_] == '^') {
      ++pos_;
      composed_ = true;
      int n = 0;
      const char* begin = text_.data() + pos_;
      const char* end = text_.data() + text_.size();
      auto [ptr, ec] = std::from_chars(begin, end, n);
      if (ec != std::errc{}) throw std::invalid_argument("exponent after '^' must be an integer");
      // No unit of a bearing model needs more than a few powers; large exponents would overflow the dimension's
      // integer exponents (and "(m^3)^-1431655765" would wrap round to a length).
      if (n < -max_exponent || n > max_exponent)
        throw std::invalid_argument("exponent after '^' must lie in [-" + std::to_string(max_exponent) + ", " +
                                    std::to_string(max_exponent) + "]");
      pos_ += static_cast<std::size_t>(ptr - begin);
      base.factor = std::pow(base.factor, n);
      base.dimension = pow(base.dimension, n);
    }
    return base;
  }

  UnitScale atom() {
    const std::size_t start = pos_;
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '*' || c == '/' || c == '^' || c == '(' || c == ')' || c == ' ' || c == '.') break;
      ++pos_;
    }
    const std::string_view name = text_.substr(start, pos_ - start);
    if (name.empty()) throw std::invalid_argument("empty unit");
    ++atom_count_;
    if (name == "1") return UnitScale{1.0, 0.0, dim::none};
    const auto& table = atoms();
    const auto it = table.find(name);
    if (it == table.end()) throw std::invalid_argument("unknown unit '" + std::string(name) + "'");
    last_offset_ = it->second.offset;
    return UnitScale{it->second.factor, 0.0, it->second.dimension};
  }

  std::string_view text_;
  std::size_t pos_ = 0;
  int atom_count_ = 0;
  bool composed_ = false;
  double last_offset_ = 0.0;
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

} // namespace

UnitScale parse_unit(std::string_view unit) {
  UnitParser parser(trim(unit));
  UnitScale scale = parser.parse();
  if (parser.single_atom()) {
    scale.offset = parser.single_offset();
  } else if (parser.single_offset() != 0.0 || unit.find("degC") != std::string_view::npos ||
             unit.find("degF") != std::string_view::npos) {
    // degC inside a compound unit (W/(m*degC)) means a temperature difference: the scale of K.
    scale.offset = 0.0;
  }
  return scale;
}

double parse_number(std::string_view text) {
  text = trim(text);
  if (text.empty()) throw std::invalid_argument("empty number");
  if (text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc{} || ptr != text.data() + text.size())
    throw std::invalid_argument("'" + std::string(text) + "' is not a number");
  if (!std::isfinite(value)) throw std::invalid_argument("'" + std::string(text) + "' is not a finite number");
  return value;
}

Quantity parse_quantity(std::string_view text) {
  text = trim(text);
  // The number ends where the unit begins: the first character that cannot continue a number.
  std::size_t split = 0;
  while (split < text.size()) {
    const char c = text[split];
    const bool numeric =
        (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+' ||
        ((c == 'e' || c == 'E') && split + 1 < text.size() &&
         ((text[split + 1] >= '0' && text[split + 1] <= '9') || text[split + 1] == '-' || text[split + 1] == '+'));
    if (!numeric) break;
    ++split;
  }
  const std::string_view number = trim(text.substr(0, split));
  const std::string_view unit = trim(text.substr(split));
  if (number.empty()) throw std::invalid_argument("no number in '" + std::string(text) + "'");
  const double value = parse_number(number);
  if (unit.empty()) {
    Quantity q;
    q.value_si = value;
    q.dimension = dim::none;
    return q;
  }
  const UnitScale scale = parse_unit(unit);
  Quantity q;
  q.value_si = value * scale.factor + scale.offset;
  q.dimension = scale.dimension;
  return q;
}

} // namespace rbsim::units
