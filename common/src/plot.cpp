// plot_png: writes the data and a gnuplot script next to the PNG (removed afterwards) and runs gnuplot.
#include "roadvib/common/plot.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace roadvib {
namespace fs = std::filesystem;

// A gnuplot string: single-quoted (no escapes), a '\n' in s joined in as "\n" (a new line of a title).
static std::string quote(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("''") : c == '\n' ? std::string("'.\"\\n\".'") : std::string(1, c);
  return o + "'";
}

// gnuplot's default line colours in an order that leaves its pale yellow (5) for an eighth series.
static const int kColours[8] = {1, 2, 3, 4, 6, 7, 8, 5};

static std::string key_command(PlotKey k, int rows) {
  switch (k) {
    case PlotKey::below:  // height: a blank line between the x label and the legend
      return std::string("set key below center noopaque nobox height 1 samplen 3 ") +
             (rows > 0 ? "vertical maxrows " + std::to_string(rows) : std::string("horizontal maxrows auto")) + "\n";
    case PlotKey::top_right: return "set key inside top right vertical opaque box\n";
    case PlotKey::top_left: return "set key inside top left vertical opaque box\n";
    case PlotKey::bottom_right: return "set key inside bottom right vertical opaque box\n";
    case PlotKey::bottom_left: return "set key inside bottom left vertical opaque box\n";
    case PlotKey::none: break;
  }
  return "unset key\n";
}

bool plot_png(const fs::path& png, const std::string& title, const std::vector<PlotPanel>& panels, int width_px,
              int height_px_per_panel) {
  fs::path dat = png;
  dat += ".dat";
  fs::path gp = png;
  gp += ".gp";
  {
    std::ofstream d(dat);
    for (const auto& p : panels)
      for (const auto& s : p.series) {
        for (std::size_t i = 0; i < s.x.size(); ++i) d << s.x[i] << ' ' << s.y[i] << '\n';
        d << "\n\n";
      }
  }
  std::ofstream g(gp);
  g << "set terminal pngcairo size " << width_px << "," << height_px_per_panel * panels.size()
    << " noenhanced font 'Sans,10'\nset output " << quote(png.string())
    << "\nset grid\nset lmargin 12\nset rmargin 4\n";  // the same plot width in every panel
  g << "set multiplot layout " << panels.size() << ",1 title " << quote(title) << " font 'Sans,11'\n";
  int block = 0;
  for (const auto& p : panels) {
    g << "set title " << quote(p.title) << "\nset xlabel " << quote(p.xlabel) << "\nset ylabel " << quote(p.ylabel)
      << "\n" << (p.logx ? "set logscale x\n" : "unset logscale x\n") << (p.logy ? "set logscale y\n" : "unset logscale y\n")
      << key_command(p.key, p.key_rows)
      << (p.markers ? "set autoscale xfix\nset offsets graph 0.02, graph 0.02, 0, 0\n"  // markers clear of the frame
                    : "set autoscale x\nset offsets 0, 0, 0, 0\n");
    g << "plot ";
    for (std::size_t i = 0; i < p.series.size(); ++i)
      g << (i ? ", " : "") << quote(dat.string()) << " index " << block++ << " with "
        << (p.markers ? "linespoints pt 7 ps 0.8" : "lines") << " lw 1.5 dt " << (p.series[i].dashed ? 2 : 1)
        << " lc " << kColours[i % 8] << " title " << quote(p.series[i].title);
    g << "\n";
  }
  g << "unset multiplot\n";
  g.close();
  std::string cmd = "gnuplot " + quote(gp.string()) + " 2>/dev/null";
  int rc = std::system(cmd.c_str());
  std::error_code ec;
  fs::remove(dat, ec);
  fs::remove(gp, ec);
  if (rc != 0 || !fs::exists(png)) {
    std::fprintf(stderr, "warning: gnuplot failed, no plot %s (the CSV results are complete)\n", png.c_str());
    return false;
  }
  return true;
}

}  // namespace roadvib
