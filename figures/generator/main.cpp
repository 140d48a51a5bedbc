// figures: writes the lecture's figures. `figures --out DIR [--only NAME[,NAME...]]
// [--format png|svg|pdf] [--dpi N] [--width W[px|mm]]`, `figures --list [--json]`.
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dynlab/cli/cli.hpp"
#include "dynlab/figures/figures.hpp"
#include "dynlab/plot2d/type_scale.hpp"
#include "dynlab/util/files.hpp"
#include "dynlab/util/number_format.hpp"

namespace {

/// `figures --list`: "name  caption" lines, or with --json one object for scripts.
void print_list(bool json) {
  using dynlab::figures::Kind;
  if (!json) {
    for (const auto& spec : dynlab::figures::registry()) std::cout << spec.name << "  " << spec.caption << "\n";
    return;
  }
  nlohmann::json list = nlohmann::json::array();
  for (const auto& spec : dynlab::figures::registry())
    list.push_back({{"name", spec.name}, {"caption", spec.caption},
                    {"kind", spec.kind == Kind::plot ? "plot" : "render"}});
  std::cout << nlohmann::json{{"figures", list}}.dump(2) << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace dynlab;
  CLI::App app{"Writes the figures of the lecture on manipulator dynamics (every number from lib)."};
  std::string out = "figures-out", format = "png";
  std::vector<std::string> only;
  bool list = false;
  app.add_option("--out", out, "output folder (created if missing)")->capture_default_str();
  app.add_option("--only", only, "draw only these figures, NAME[,NAME...] (see --list), in one run")
      ->delimiter(',');
  app.add_option("--format", format, "png, svg or pdf (3D figures: image inside an SVG/PDF page)")
      ->capture_default_str();
  std::string dpi_text, width_text;
  const std::string default_dpi = format_number(plot2d::default_dpi, NumberStyle::significant(6));
  app.add_option("--dpi", dpi_text,
                 "raster resolution: PNG dots per inch (2D default " + default_dpi +
                     "); 3D figures are rendered so that their print width (" +
                     format_number(figures::render_print_width_pt / 72, NumberStyle::significant(6)) +
                     " in) has it, also inside SVG/PDF pages");
  app.add_option("--width", width_text,
                 "raster width: W or Wpx (pixels) or Wmm (millimetres at --dpi, default " + default_dpi + ")");
  bool json = false;
  CLI::Option* list_flag = app.add_flag("--list", list, "print each figure's name and caption");
  app.add_flag("--json", json, "with --list: print one JSON object, {\"figures\": [{name, caption, kind}]}")
      ->needs(list_flag);
  if (int rc = cli::parse(app, argc, argv); rc >= 0) return rc;
  return cli::guarded("figures", [&] {
    if (list) {
      print_list(json);
      return 0;
    }
    plot2d::Format fmt;
    figures::ExportOptions export_options;
    try {
      if (!dpi_text.empty()) export_options.dpi = figures::parse_dpi(dpi_text);
      if (!width_text.empty())
        export_options.width_px = figures::parse_width(width_text, export_options.dpi.value_or(plot2d::default_dpi));
      fmt = figures::parse_format(format);
      figures::prepare_output_folder(out);
    } catch (const figures::FigureError& e) {
      throw cli::UsageError(e.what());
    }
    std::vector<std::string> names;
    if (!only.empty()) {
      for (const std::string& name : only) {
        try {
          names.push_back(figures::find(name).name);
        } catch (const figures::FigureError& e) {
          throw cli::UsageError(e.what());
        }
      }
    } else {
      for (const auto& spec : figures::registry()) names.push_back(spec.name);
    }
    // Every file this run writes is checked before the first is drawn: a link, a FIFO or a
    // read-only file among them refuses the run, rather than half of it being written.
    for (const std::string& name : names)
      check_writable_target((std::filesystem::path(out) / (name + "." + figures::extension(fmt))).string());
    figures::Context ctx;
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < names.size(); ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      std::filesystem::path path;
      try {
        path = figures::generate(ctx, names[i], out, fmt, export_options);
      } catch (const figures::FigureError& e) {
        throw cli::UsageError(e.what());
      }
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      std::cout << "[" << i + 1 << "/" << names.size() << "] " << path.filename().string() << "  ("
                << static_cast<int>(ms) << " ms)" << std::endl;
    }
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << names.size() << " figure(s) in " << out << " (" << format_number(s, NumberStyle::decimals(1)) << " s)\n";
    return 0;
  });
}
