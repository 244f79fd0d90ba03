#include "rbsim/io/slip_series.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

#include "rbsim/core/constants.hpp"
#include "rbsim/core/errors.hpp"
#include "rbsim/core/text_file.hpp"

namespace rbsim {

namespace {

constexpr const char* key = "slip.series";

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream is(line);
  while (std::getline(is, cell, ',')) {
    const auto b = cell.find_first_not_of(" \t\r"), e = cell.find_last_not_of(" \t\r");
    cells.push_back(b == std::string::npos ? std::string() : cell.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

} // namespace

std::vector<SlipSample> parse_slip_series(const std::string& text, const std::string& file, bool shaft_model) {
  std::istringstream in(text);
  std::string line;
  int row = 0;
  std::vector<std::string> header;
  std::vector<SlipSample> samples;
  std::map<std::string, std::size_t> col;
  const auto where = [&](int r) { return "file '" + file + "', row " + std::to_string(r); };
  while (std::getline(in, line)) {
    ++row;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    const std::vector<std::string> cells = split_csv_line(line);
    if (header.empty()) {
      header = cells;
      for (std::size_t i = 0; i < header.size(); ++i)
        if (!col.emplace(header[i], i).second)
          throw InputError(key, where(row) + ": column '" + header[i] + "' appears twice");
      for (const char* required : {"time_s", "shaft_speed_rpm", "oil_temperature_degC"})
        if (!col.count(required))
          throw InputError(key, where(row) + ": missing column '" + std::string(required) + "'");
      const bool torque = col.count("torque_Nm") != 0, load = col.count("radial_load_N") != 0;
      if (torque == load)
        throw InputError(key, where(row) + ": needs exactly one of the columns 'radial_load_N' and 'torque_Nm'");
      if (torque && !shaft_model)
        throw InputError(key, where(row) + ": column 'torque_Nm' needs the shaft geometry of [slip.shaft]");
      if (load && shaft_model)
        throw InputError(key, where(row) + ": with [slip.shaft] the loads come from 'torque_Nm', not 'radial_load_N'");
      continue;
    }
    if (cells.size() != header.size())
      throw InputError(key, where(row) + ": " + std::to_string(cells.size()) + " cells, the header has " +
                                std::to_string(header.size()));
    const auto number = [&](const char* name, double fallback, bool required) {
      const auto it = col.find(name);
      if (it == col.end()) {
        if (required) throw InputError(key, where(row) + ": missing column '" + std::string(name) + "'");
        return fallback;
      }
      const std::string& c = cells[it->second];
      double v = 0.0;
      const auto [end, ec] = std::from_chars(c.data(), c.data() + c.size(), v);
      if (c.empty() || ec != std::errc() || end != c.data() + c.size() || !std::isfinite(v))
        throw InputError(key, where(row) + ", column '" + name + "': '" + c + "' is not a finite number");
      return v;
    };
    SlipSample s;
    s.time_s = number("time_s", 0.0, true);
    const double rpm = number("shaft_speed_rpm", 0.0, true);
    if (rpm < 0.0)
      throw InputError(key, where(row) + ", column 'shaft_speed_rpm': " + cells[col["shaft_speed_rpm"]] +
                                " must not be negative");
    s.inner_speed_rad_s = rpm * constants::rpm_to_rad_per_s;
    s.oil_temperature_K = number("oil_temperature_degC", 0.0, true) + 273.15;
    if (!(s.oil_temperature_K > 200.0 && s.oil_temperature_K < 500.0))
      throw InputError(key, where(row) + ", column 'oil_temperature_degC': " + cells[col["oil_temperature_degC"]] +
                                " is outside -73..227 degC");
    if (shaft_model) {
      s.has_torque = true;
      s.torque_Nm = number("torque_Nm", 0.0, true);
      s.bending_y_Nm = number("bending_moment_y_Nm", 0.0, false);
      s.bending_z_Nm = number("bending_moment_z_Nm", 0.0, false);
      s.disk_force_N = number("disk_force_N", 0.0, false);
    } else {
      s.radial_load_N = number("radial_load_N", 0.0, true);
      if (s.radial_load_N < 0.0)
        throw InputError(key, where(row) + ", column 'radial_load_N': " + cells[col["radial_load_N"]] +
                                  " must not be negative");
      s.load_azimuth_rad = number("load_azimuth_deg", 0.0, false) * constants::pi / 180.0;
    }
    if (!samples.empty() && !(s.time_s > samples.back().time_s))
      throw InputError(key, where(row) + ", column 'time_s': " + cells[col["time_s"]] +
                                " is not after the previous row's time (times must increase)");
    samples.push_back(s);
  }
  if (header.empty()) throw InputError(key, "file '" + file + "' has no header row");
  if (samples.empty()) throw InputError(key, "file '" + file + "' has no data rows");
  return samples;
}

std::vector<SlipSample> read_slip_series(const std::string& path, bool shaft_model) {
  return parse_slip_series(read_text_file(path, max_series_file_bytes, key), path, shaft_model);
}

std::string resolve_case_path(const Case& c, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute() || c.source_dir.empty()) return p.string();
  return (std::filesystem::path(c.source_dir) / p).string();
}

std::string slip_series_csv(const std::vector<SlipSeriesRow>& rows) {
  std::ostringstream os;
  os << std::setprecision(8)
     << "time_s,shaft_speed_rpm,oil_temperature_degC,radial_load_N,load_azimuth_deg,cage_slip,roller_slip_min,"
        "roller_slip_max,load_zone_half_angle_deg,status,error\n";
  for (const SlipSeriesRow& r : rows) {
    const SlipSample& s = r.sample;
    os << s.time_s << "," << s.inner_speed_rad_s / constants::rpm_to_rad_per_s << "," << s.oil_temperature_K - 273.15
       << ",";
    if (r.ok)
      os << r.load.magnitude_N << "," << r.load.azimuth_rad * 180.0 / constants::pi << "," << r.cage_slip << ","
         << r.roller_slip_min << "," << r.roller_slip_max << "," << r.load_zone_half_angle_rad * 180.0 / constants::pi;
    else
      os << ",,,,,"; // a failed sample's results are empty, never numbers
    os << "," << (!r.ok ? "failed" : (r.stationary ? "stationary" : "ok")) << ",";
    std::string e = r.error;
    for (char& ch : e)
      if (ch == ',' || ch == '\n' || ch == '"') ch = ';';
    os << e << "\n";
  }
  return os.str();
}

std::string slip_orbit_csv(const SlipRun& run) {
  const SlipResult& r = run.result;
  std::ostringstream os;
  os << std::setprecision(8)
     << "azimuth_deg,roller_slip,roller_speed_rpm,inner_load_N,outer_load_N,pocket_force_N,inner_traction_N,"
        "outer_traction_N";
  if (run.harris) os << ",harris_roller_slip";
  os << "\n";
  for (std::size_t k = 0; k < r.azimuth_rad.size(); ++k) {
    os << r.azimuth_rad[k] * 180.0 / constants::pi << "," << r.roller_slip[k] << ","
       << r.roller_speed_rad_s[k] / constants::rpm_to_rad_per_s << "," << r.inner_load_N[k] << "," << r.outer_load_N[k]
       << "," << r.pocket_force_N[k] << "," << r.inner_traction_N[k] << "," << r.outer_traction_N[k];
    if (run.harris) os << "," << run.harris->roller_slip[k];
    os << "\n";
  }
  return os.str();
}

} // namespace rbsim
