#include "blocking/sphere_picture.h"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace apart {

void write_sphere_svg(std::ostream& out, const BlockingTable& table, size_t part, const PartSet& remaining, Scope scope,
                      const std::string& title) {
  const double radius = 180, gap = 60, margin = 40, top = 70;
  const double width = 2 * (2 * radius) + gap + 2 * margin, height = 2 * radius + top + 60;
  const double cx[2] = {margin + radius, margin + 3 * radius + gap}, cy = top + radius;
  std::vector<size_t> free = table.removable(part, remaining, scope);
  std::vector<bool> is_free(table.cell_count(), false);
  for (size_t c : free) is_free[c] = true;
  auto escape = [](const std::string& s) {
    std::string e;
    for (char ch : s) e += ch == '<' ? "&lt;" : ch == '>' ? "&gt;" : ch == '&' ? "&amp;" : std::string(1, ch);
    return e;
  };
  out << std::fixed << std::setprecision(2);
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height << "\" viewBox=\"0 0 " << width
      << " " << height << "\" font-family=\"Helvetica, Arial, sans-serif\">\n";
  out << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  out << "<text x=\"" << width / 2 << "\" y=\"28\" text-anchor=\"middle\" font-size=\"18\">" << escape(title) << "</text>\n";
  out << "<text x=\"" << width / 2 << "\" y=\"50\" text-anchor=\"middle\" font-size=\"13\" fill=\"#444\">free in " << free.size()
      << " of " << table.cell_count() << (table.continuous() ? " cells" : " directions")
      << " (green); rings: vertex cells, small dots: edges, large dots: faces</text>\n";
  const char* labels[2] = {"upper hemisphere, z >= 0 (x right, y up)", "lower hemisphere, z < 0 (seen from below: x left, y up)"};
  for (int h = 0; h < 2; ++h) {
    out << "<circle cx=\"" << cx[h] << "\" cy=\"" << cy << "\" r=\"" << radius << "\" fill=\"#f7f7f7\" stroke=\"#888\"/>\n";
    out << "<text x=\"" << cx[h] << "\" y=\"" << cy + radius + 28 << "\" text-anchor=\"middle\" font-size=\"13\">" << escape(labels[h])
        << "</text>\n";
  }
  // Blocked marks first, free ones on top.
  for (int pass = 0; pass < 2; ++pass)
    for (size_t c = 0; c < table.cell_count(); ++c) {
      if (is_free[c] != (pass == 1)) continue;
      const Vec3& d = table.cells()[c].representative;
      const std::array<double, 3> u = unit_doubles(d);  // a representative from --directions may be past doubles
      const double x = u[0], y = u[1], z = u[2];
      int h = z >= 0 ? 0 : 1;
      double zz = h == 0 ? z : -z, xx = h == 0 ? x : -x;  // the lower hemisphere seen from below
      double k = std::sqrt(2 / (1 + zz)) / std::sqrt(2.0);  // equal-area, the hemisphere's rim at radius 1
      double px = cx[h] + radius * k * xx, py = cy - radius * k * y;
      const char* colour = is_free[c] ? "#1a9641" : "#bbbbbb";
      int dim = table.cells()[c].dimension;
      if (!table.continuous() || dim == 0)
        out << "<g><title>" << to_string(d) << "</title><circle cx=\"" << px << "\" cy=\"" << py << "\" r=\""
            << (table.continuous() ? 3.5 : 6) << "\" fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"2\"/></g>\n";
      else
        out << "<g><title>" << to_string(d) << "</title><circle cx=\"" << px << "\" cy=\"" << py << "\" r=\""
            << (dim == 1 ? 1.4 : 2.6) << "\" fill=\"" << colour << "\" stroke=\"none\"/></g>\n";
    }
  out << "</svg>\n";
}

}  // namespace apart
