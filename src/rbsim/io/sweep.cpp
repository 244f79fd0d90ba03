#include "rbsim/io/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <iomanip>
#include <limits>
#include <set>
#include <sstream>
#include <thread>

#include "rbsim/app/pipeline.hpp"
#include "rbsim/core/constants.hpp"
#include "rbsim/core/errors.hpp"
#include "rbsim/core/units.hpp"
#include "rbsim/io/case_loader.hpp"
#include "rbsim/io/toml_edit.hpp"

namespace rbsim {

namespace {

std::string number_text(double v) {
  std::ostringstream os;
  os << std::setprecision(12) << v;
  return os.str();
}

void set_value(toml::table& t, const std::string& key, const std::string& value, bool as_number) {
  if (as_number)
    set_at(t, key, units::parse_number(value), "--vary");
  else
    set_at(t, key, value, "--vary");
}

std::map<std::string, double> main_outputs(const Results& r) {
  std::map<std::string, double> o;
  if (r.quasi_static) {
    const QuasiStaticResult& q = *r.quasi_static;
    o["quasi_static.max_inner_load_N"] = q.max_inner_load_N;
    o["quasi_static.max_outer_load_N"] = q.max_outer_load_N;
    o["quasi_static.max_inner_pressure_Pa"] = q.max_inner_pressure_Pa;
    o["quasi_static.max_outer_pressure_Pa"] = q.max_outer_pressure_Pa;
    o["quasi_static.radial_displacement_m"] = q.radial_displacement_m;
    o["quasi_static.axial_displacement_m"] = q.axial_displacement_m;
    o["quasi_static.cage_speed_rpm"] = q.cage_speed_rad_s / constants::rpm_to_rad_per_s;
    double film = std::numeric_limits<double>::infinity();
    for (const ElementReport& e : q.elements)
      for (const ContactReport* k : {&e.inner, &e.outer})
        if (k->loaded && k->film_min_m > 0.0) film = std::min(film, k->film_min_m);
    if (std::isfinite(film)) o["quasi_static.min_film_m"] = film;
  }
  if (!r.losses.empty()) {
    const LossReport& l = r.losses.front();
    o["losses.total_W"] = l.total_W;
    o["losses.torque_Nm"] = l.torque_Nm;
    for (const auto& [k, v] : l.by_source_W) o["losses.by_source_W." + k] = v;
  }
  if (r.thermal)
    for (std::size_t i = 0; i < r.thermal->names.size(); ++i)
      o["thermal.temperatures_degC." + r.thermal->names[i]] = r.thermal->T_degC.back()[i];
  if (r.fem) {
    const FemRun& f = *r.fem;
    if (f.model != "rig") {
      o["fem.max_temperatures_degC.outer_raceway"] = f.surfaces.at("outer_raceway").max_K - 273.15;
      o["fem.max_temperatures_degC.outer_ring_surface"] = f.surfaces.at("outer_surface").max_K - 273.15;
      o["fem.max_temperatures_degC.needles"] = f.bodies.at("needles").max_K - 273.15;
      o["fem.max_temperatures_degC.shaft_surface"] = f.surfaces.at("shaft_surface").max_K - 273.15;
    } else {
      o["fem.iterations"] = static_cast<double>(f.iterations.size());
    }
    for (std::size_t k = 0; k < f.probe_names.size(); ++k)
      o["fem.probes_degC." + f.probe_names[k]] = f.probes_K[k] - 273.15;
    o["fem.heat_W"] = f.heat_W;
  }
  return o;
}

} // namespace

SweepAxis parse_sweep_axis(const std::string& spec, const toml::table& base) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--vary", "\"" + spec + "\" is not KEY=START:STOP:COUNT[ UNIT]");
  SweepAxis axis;
  axis.key = spec.substr(0, eq);
  std::string range = spec.substr(eq + 1);
  std::string unit;
  const auto space = range.find(' ');
  if (space != std::string::npos) {
    unit = range.substr(space + 1);
    range = range.substr(0, space);
  }
  const std::vector<std::string> parts = split_text(range, ':');
  if (parts.size() != 3) throw InputError("--vary", "\"" + spec + "\" needs START:STOP:COUNT");
  double start = 0.0, stop = 0.0, count_d = 0.0;
  try {
    start = units::parse_number(parts[0]);
    stop = units::parse_number(parts[1]);
    count_d = units::parse_number(parts[2]);
  } catch (const std::invalid_argument& e) { throw InputError("--vary", "\"" + spec + "\": " + e.what()); }
  if (!(count_d >= 1.0 && count_d <= 1e6 && count_d == std::floor(count_d)))
    throw InputError("--vary", "\"" + spec + "\": COUNT must be an integer in [1, 1e6]");
  toml::table copy = base;
  const toml::node* existing = node_at(copy, axis.key);
  if (existing == nullptr) throw InputError(axis.key, "--vary names a key that the case does not set");
  const bool dimensionless = existing->is_number();
  if (!dimensionless && unit.empty()) {
    const auto* s = existing->as_string();
    if (s == nullptr) throw InputError(axis.key, "--vary needs a numeric or quantity key");
    std::string text = s->get();
    std::size_t i = 0;
    while (i < text.size() && (std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == '.' || text[i] == '-' ||
                               text[i] == '+' || text[i] == 'e' || text[i] == 'E'))
      ++i;
    unit = text.substr(i);
    while (!unit.empty() && unit.front() == ' ') unit.erase(unit.begin());
  }
  const int count = static_cast<int>(count_d);
  for (int k = 0; k < count; ++k) {
    const double v = count == 1 ? start : start + (stop - start) * k / (count - 1);
    axis.values.push_back(dimensionless ? number_text(v) : number_text(v) + " " + unit);
  }
  return axis;
}

std::vector<SweepPoint> run_sweep(const toml::table& base, const std::vector<SweepAxis>& axes, unsigned threads) {
  std::size_t total = 1;
  for (const SweepAxis& a : axes) total *= a.values.size();
  std::vector<SweepPoint> points(total);
  for (std::size_t p = 0; p < total; ++p) {
    std::size_t rest = p;
    points[p].values.resize(axes.size());
    for (std::size_t a = axes.size(); a-- > 0;) {
      points[p].values[a] = axes[a].values[rest % axes[a].values.size()];
      rest /= axes[a].values.size();
    }
  }
  std::atomic<std::size_t> next{0};
  const auto worker = [&]() {
    for (std::size_t p = next++; p < total; p = next++) {
      SweepPoint& pt = points[p];
      try {
        toml::table t = base;
        for (std::size_t a = 0; a < axes.size(); ++a) {
          const toml::node* n = node_at(t, axes[a].key);
          set_value(t, axes[a].key, pt.values[a], n != nullptr && n->is_number());
        }
        const Case c = load_case_table(t);
        pt.outputs = main_outputs(run_case(c));
        pt.ok = true;
      } catch (const std::exception& e) {
        pt.ok = false;
        pt.error = e.what();
      }
    }
  };
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::thread> pool;
  for (unsigned i = 1; i < threads; ++i) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  return points;
}

std::string sweep_csv(const std::vector<SweepAxis>& axes, const std::vector<SweepPoint>& points) {
  std::vector<std::string> columns;
  std::set<std::string> seen;
  for (const SweepPoint& p : points)
    for (const auto& [k, v] : p.outputs)
      if (seen.insert(k).second) columns.push_back(k);
  std::sort(columns.begin(), columns.end());
  const auto quoted = [](std::string s) {
    std::string out = "\"";
    for (char ch : s) out += ch == '"' ? std::string("\"\"") : std::string(1, ch == '\n' ? ' ' : ch);
    return out + "\"";
  };
  std::ostringstream os;
  os << std::setprecision(10);
  for (const SweepAxis& a : axes) os << a.key << ",";
  os << "status,error";
  for (const std::string& c : columns) os << "," << c;
  os << "\n";
  for (const SweepPoint& p : points) {
    for (const std::string& v : p.values) os << quoted(v) << ",";
    os << (p.ok ? "ok" : "failed") << "," << (p.ok ? "" : quoted(p.error));
    for (const std::string& c : columns) {
      const auto it = p.outputs.find(c);
      os << ",";
      if (it != p.outputs.end() && std::isfinite(it->second)) os << it->second;
    }
    os << "\n";
  }
  return os.str();
}

} // namespace rbsim
