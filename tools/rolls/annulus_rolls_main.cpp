// annulus-rolls: the roll analysis of written field files, redone from their
// block data with the package's analysis (src/USER-ANNULUS/annulus_rolls.h)
// and, optionally, another criterion or a part of the window
// (docs/annulus_rolls.rst).
#include "annulus_field_file.h"
#include "annulus_rolls.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace annulus;

struct Options {
  std::vector<std::string> paths;
  std::string blocks;
  bool json = false, cells = false, rows = false, defaults = false;
  // Criterion keys given on the command line (NaN: the file's own), in the
  // order of kCriterionKeys.
  double given[std::size(kCriterionKeys)] = {NAN, NAN, NAN, NAN, NAN, NAN};
};

struct Result {
  std::string path;
  FieldWindow window;
  RollAnalysis rolls;
};

// The field files a path names: the file itself, or every file called
// fields.txt below a directory, in order.
std::vector<std::string> field_files(const std::string &path)
{
  namespace fs = std::filesystem;
  std::error_code error;
  if (!fs::exists(path, error)) throw std::runtime_error(path + ": no such file or directory");
  if (!fs::is_directory(path, error)) return {path};
  std::vector<std::string> found;
  for (const auto &entry : fs::recursive_directory_iterator(path, error))
    if (entry.is_regular_file() && entry.path().filename() == "fields.txt")
      found.push_back(entry.path().string());
  if (error) throw std::runtime_error(path + ": cannot list: " + error.message());
  if (found.empty()) throw std::runtime_error(path + ": no fields.txt below this directory");
  std::sort(found.begin(), found.end());
  return found;
}

void parse_blocks(const std::string &text, int &first, int &last)
{
  const auto colon = text.find(':');
  try {
    if (colon == std::string::npos) throw std::invalid_argument("");
    std::size_t used = 0;
    first = std::stoi(text.substr(0, colon), &used);
    if (used != colon) throw std::invalid_argument("");
    const std::string tail = text.substr(colon + 1);
    last = std::stoi(tail, &used);
    if (used != tail.size()) throw std::invalid_argument("");
  } catch (const std::exception &) {
    throw std::runtime_error("--blocks " + text + ": expected FIRST:LAST, whole numbers from 1");
  }
  if (first < 1 || last < first)
    throw std::runtime_error("--blocks " + text + ": needs 1 <= FIRST <= LAST");
}

RollCriterion criterion_for(const Options &o, const FieldWindow &w)
{
  RollCriterion c = o.defaults ? RollCriterion{} : w.criterion;
  for (std::size_t k = 0; k < std::size(kCriterionKeys); ++k)
    if (!std::isnan(o.given[k])) c.*kCriterionKeys[k].field = o.given[k];
  return c;
}

std::string json_number(double x)
{
  if (!std::isfinite(x)) return "null";
  char text[32];
  std::snprintf(text, sizeof text, "%.8g", x);
  return text;
}

std::string json_string(const std::string &s)
{
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

void write_json(std::ostream &out, const std::vector<Result> &results)
{
  out << "[";
  for (std::size_t i = 0; i < results.size(); ++i) {
    const Result &r = results[i];
    const RollAnalysis &a = r.rolls;
    const RollCriterion &c = a.criterion;
    out << (i ? ",\n " : "\n ") << "{\"path\": " << json_string(r.path)
        << ", \"source\": " << json_string(r.window.source)
        << ", \"reduced\": " << (r.window.reduced ? "true" : "false") << ", \"blocks\": ["
        << r.window.first_block << ", " << r.window.last_block << "]"
        << ", \"blocks_in_file\": " << r.window.blocks_in_file
        << ", \"class\": " << json_string(roll_class_name(a.roll_class))
        << ", \"code\": " << static_cast<int>(a.roll_class)
        << ", \"strength\": " << json_number(a.strength)
        << ", \"strength_error\": " << json_number(a.strength_error)
        << ", \"order\": " << json_number(a.order)
        << ", \"order_error\": " << json_number(a.order_error)
        << ", \"upflow_r\": " << json_number(a.upflow_radius)
        << ", \"criterion\": {\"wall_band\": " << json_number(c.wall_band)
        << ", \"bulk_fraction\": " << json_number(c.bulk_fraction)
        << ", \"height_fraction\": " << json_number(c.height_fraction)
        << ", \"flux_fraction\": " << json_number(c.flux_fraction)
        << ", \"significance\": " << json_number(c.significance)
        << ", \"cell_significance\": " << json_number(c.cell_significance) << "}"
        << ", \"bulk\": {\"rows\": " << a.bulk_rows << ", \"z_lo\": " << json_number(a.bulk_z_lo)
        << ", \"top\": " << json_number(a.bulk_z_top)
        << ", \"flux_threshold\": " << json_number(a.flux_threshold) << "}";
    for (const WallFlux *w : {&a.inner, &a.outer})
      out << ", \"" << (w == &a.inner ? "inner" : "outer")
          << "\": {\"verdict\": " << json_string(wall_verdict_name(w->verdict))
          << ", \"rows\": " << w->rows << ", \"down\": " << w->down << ", \"up\": " << w->up
          << ", \"confidence\": " << json_number(w->confidence)
          << ", \"mean_down_flux\": " << json_number(w->mean_flux)
          << ", \"error\": " << json_number(w->mean_flux_error) << "}";
    out << ", \"autocorrelation\": {\"psi_positive\": " << json_number(a.autocorrelation[0])
        << ", \"psi_negative\": " << json_number(a.autocorrelation[1])
        << ", \"order\": " << json_number(a.autocorrelation[2]) << "}";
    if (r.window.walls)
      out << ", \"e_iw\": " << json_number(r.window.inner_restitution)
          << ", \"e_ow\": " << json_number(r.window.outer_restitution)
          << ", \"equal_dissipation_e_ow\": " << json_number(r.window.equal_dissipation);
    out << ", \"cells\": [";
    for (std::size_t k = 0; k < a.cells.size(); ++k) {
      const RollCell &cell = a.cells[k];
      out << (k ? ", " : "")
          << "{\"sense\": " << json_string(cell.sign > 0 ? "clockwise" : "counterclockwise")
          << ", \"kind\": " << json_string(cell_kind_name(cell.kind))
          << ", \"psi\": " << json_number(cell.psi) << ", \"error\": " << json_number(cell.error)
          << ", \"r\": " << json_number(cell.r) << ", \"z\": " << json_number(cell.z)
          << ", \"extent_r\": [" << json_number(cell.r_min) << ", " << json_number(cell.r_max)
          << "], \"extent_z\": [" << json_number(cell.z_min) << ", " << json_number(cell.z_max)
          << "], \"centre\": [" << json_number(cell.r_centre) << ", " << json_number(cell.z_centre)
          << "], \"edges\": " << cell.edges
          << ", \"height_share\": " << json_number(cell.height_share)
          << ", \"touches\": {\"inner\": " << (cell.touches_inner ? "true" : "false")
          << ", \"outer\": " << (cell.touches_outer ? "true" : "false")
          << ", \"base\": " << (cell.touches_base ? "true" : "false") << "}}";
    }
    out << "]}";
  }
  out << "\n]\n";
}

void write_table(std::ostream &out, const std::vector<Result> &results, bool with_cells,
                 bool with_rows)
{
  char line[512];
  for (const Result &r : results) {
    const RollAnalysis &a = r.rolls;
    int eddies = 0;
    for (const RollCell &c : a.cells) eddies += c.kind == CellKind::Eddy ? 1 : 0;
    std::snprintf(line, sizeof line,
                  "%s blocks %d-%d: %s strength %.4g +- %.2g order %.3f +- %.3f inner %s (%d/%d "
                  "down, p %.4f) outer %s (%d/%d down, p %.4f) cells %zu eddies %d\n",
                  r.path.c_str(), r.window.first_block, r.window.last_block,
                  roll_class_name(a.roll_class), a.strength, a.strength_error, a.order,
                  a.order_error, wall_verdict_name(a.inner.verdict), a.inner.down, a.inner.rows,
                  a.inner.confidence, wall_verdict_name(a.outer.verdict), a.outer.down,
                  a.outer.rows, a.outer.confidence, a.cells.size(), eddies);
    out << line;
    if (with_rows) {
      std::snprintf(line, sizeof line,
                    "  bulk rows %d, z %.4g to %.4g (top %.4g), flux threshold %.4g\n"
                    "  %8s %22s %22s\n",
                    a.bulk_rows, a.bulk_z_lo, a.bulk_z_lo + (a.bulk_rows - 1) * r.window.grid.dz(),
                    a.bulk_z_top, a.flux_threshold, "z", "inner down-flux", "outer down-flux");
      out << line;
      const char *state[3] = {"below", "", "above"};
      for (int iz = 0; iz < r.window.grid.nz(); ++iz) {
        if (std::isnan(a.inner.flux[iz]) && std::isnan(a.outer.flux[iz])) continue;
        std::snprintf(line, sizeof line, "  %8.4g %9.4g +- %-7.2g %-9s %9.4g +- %-7.2g %s\n",
                      r.window.grid.z_centre(iz), a.inner.flux[iz], a.inner.flux_error[iz],
                      state[a.inner.state[iz] + 1], a.outer.flux[iz], a.outer.flux_error[iz],
                      state[a.outer.state[iz] + 1]);
        out << line;
      }
    }
    if (!with_cells) continue;
    for (const RollCell &c : a.cells) {
      std::snprintf(line, sizeof line,
                    "  %s %s psi %.4g +- %.2g at r %.4g z %.4g, r %.4g-%.4g z %.4g-%.4g, "
                    "height share %.2f%s%s%s\n",
                    c.sign > 0 ? "clockwise" : "counterclockwise", cell_kind_name(c.kind), c.psi,
                    c.error, c.r, c.z, c.r_min, c.r_max, c.z_min, c.z_max, c.height_share,
                    c.touches_inner ? ", inner wall" : "", c.touches_outer ? ", outer wall" : "",
                    c.touches_base ? ", base" : "");
      out << line;
    }
  }
}

}    // namespace

int main(int argc, char **argv)
{
  CLI::App app{"annulus-rolls: the roll analysis of written field files, redone from their "
               "blocks (docs/annulus_rolls.rst)",
               "annulus-rolls"};
  Options o;
  app.add_option("paths", o.paths,
                 "field files (FILE, with FILE.blocks beside it) or directories (every "
                 "fields.txt below them)")
      ->required();
  app.add_option("--blocks", o.blocks,
                 "analyse blocks FIRST to LAST (1-based, inclusive) instead of the whole window")
      ->type_name("FIRST:LAST");
  app.add_flag("--defaults", o.defaults,
               "start from the package's default criterion instead of each file's own");
  for (std::size_t k = 0; k < std::size(kCriterionKeys); ++k) {
    std::string option = std::string("--") + kCriterionKeys[k].name;
    std::replace(option.begin(), option.end(), '_', '-');
    app.add_option(option, o.given[k],
                   std::string("the criterion's ") + kCriterionKeys[k].name +
                       " (docs/fix_annulus_ave.rst)");
  }
  app.add_flag("--json", o.json, "write JSON instead of a line per file");
  app.add_flag("--cells", o.cells, "list every cell under its file's line");
  app.add_flag("--rows", o.rows, "list each bulk row's down-flux at the two walls");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp &) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::ParseError &e) {
    std::cerr << "annulus-rolls: error: " << e.what() << " (see annulus-rolls --help)\n";
    return 2;
  }
  try {
    int first = 1, last = 0;
    if (!o.blocks.empty()) parse_blocks(o.blocks, first, last);
    std::vector<Result> results;
    for (const std::string &p : o.paths)
      for (const std::string &file : field_files(p)) {
        Result r;
        r.path = file;
        r.window = read_field_window(file, first, last);
        const RollCriterion c = criterion_for(o, r.window);
        const std::string invalid = criterion_error(c);
        if (!invalid.empty()) throw std::runtime_error("criterion: " + invalid);
        r.rolls = analyse_rolls(r.window.grid, r.window.input, c);
        if (!r.rolls.skipped.empty()) throw std::runtime_error(file + ": " + r.rolls.skipped);
        results.push_back(std::move(r));
      }
    if (o.json)
      write_json(std::cout, results);
    else
      write_table(std::cout, results, o.cells, o.rows);
  } catch (const std::exception &e) {
    std::cerr << "annulus-rolls: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
