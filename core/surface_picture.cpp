#include "core/surface_picture.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <vector>

namespace simchair {
namespace {

struct Face {
  std::vector<int> points;   // around the face: corner, mid-side, corner, ...
  int cell;
};

// VTK's quadratic wedge (type 26): corners 0-2 (bottom), 3-5 (top), mid-side
// points 6-8 of the bottom edges, 9-11 of the top, 12-14 of the vertical ones.
constexpr std::array<std::array<int, 8>, 3> kWedgeQuads = {{{0, 6, 1, 13, 4, 9, 3, 12},
                                                            {1, 7, 2, 14, 5, 10, 4, 13},
                                                            {2, 8, 0, 12, 3, 11, 5, 14}}};
constexpr std::array<std::array<int, 6>, 2> kWedgeTriangles = {{{0, 6, 1, 7, 2, 8}, {3, 11, 5, 10, 4, 9}}};

// The faces to draw: every planar cell, and a wedge face that no other wedge
// shares (a face seen twice is inside).
std::vector<Face> Faces(const VtkUnstructuredGrid& grid) {
  std::vector<Face> faces, wedge_faces;
  std::map<std::vector<int>, int> seen;   // sorted corners -> index in `wedge_faces`, or -1 once shared
  auto add = [&](const std::vector<int>& around, int corners, int cell) {
    std::vector<int> key;
    for (int k = 0; k < corners; ++k) key.push_back(around[static_cast<size_t>(2 * k)]);
    std::sort(key.begin(), key.end());
    const auto [it, fresh] = seen.emplace(key, static_cast<int>(wedge_faces.size()));
    if (fresh) wedge_faces.push_back({around, cell});
    else it->second = -1;
  };
  for (size_t c = 0; c < grid.cells.size(); ++c) {
    const std::vector<int>& n = grid.cells[c];
    const int cell = static_cast<int>(c);
    if (grid.cell_types[c] == VtkCellType::kQuadraticWedge && n.size() == 15) {
      for (const auto& t : kWedgeTriangles) add({n[t[0]], n[t[1]], n[t[2]], n[t[3]], n[t[4]], n[t[5]]}, 3, cell);
      for (const auto& q : kWedgeQuads) {
        std::vector<int> around;
        for (int k : q) around.push_back(n[static_cast<size_t>(k)]);
        add(around, 4, cell);
      }
    } else if (grid.cell_types[c] == VtkCellType::kQuadraticTriangle && n.size() == 6) {
      faces.push_back({{n[0], n[3], n[1], n[4], n[2], n[5]}, cell});
    }
  }
  for (const auto& [key, index] : seen)
    if (index >= 0) faces.push_back(wedge_faces[static_cast<size_t>(index)]);
  return faces;
}

// A perceptually ordered map (viridis' five anchors), t in [0, 1].
std::string Colour(double t) {
  static constexpr double kStops[5][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * 4.0;
  const int i = std::min(3, static_cast<int>(t));
  const double w = t - i;
  char hex[8];
  std::snprintf(hex, sizeof hex, "#%02x%02x%02x", static_cast<int>(kStops[i][0] + w * (kStops[i + 1][0] - kStops[i][0])),
                static_cast<int>(kStops[i][1] + w * (kStops[i + 1][1] - kStops[i][1])),
                static_cast<int>(kStops[i][2] + w * (kStops[i + 1][2] - kStops[i][2])));
  return hex;
}

std::string Escaped(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '&' ? "&amp;" : c == '<' ? "&lt;" : c == '>' ? "&gt;" : std::string(1, c);
  return out;
}

std::string Number(double v, const char* format) {
  char text[64];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

}  // namespace

int SurfaceFaceCount(const VtkUnstructuredGrid& grid) { return static_cast<int>(Faces(grid).size()); }

std::string SurfacePictureSvg(const VtkUnstructuredGrid& grid, const std::string& cell_field, const std::string& title,
                              const SurfaceView& view) {
  const VtkField* field = nullptr;
  for (const VtkField& f : grid.cell_data)
    if (f.name == cell_field && f.values.cols() == 1) field = &f;
  if (!field) throw std::invalid_argument("SurfacePictureSvg: no one-component cell field '" + cell_field + "'");
  const std::vector<Face> faces = Faces(grid);
  if (faces.empty()) throw std::invalid_argument("SurfacePictureSvg: no quadratic wedges or triangles to draw");
  // Screen axes: right = up x towards_eye, then up' = towards_eye x right.
  const Eigen::Vector3d e = view.towards_eye.normalized();
  const Eigen::Vector3d right = view.up.cross(e).normalized();
  const Eigen::Vector3d screen_up = e.cross(right);
  Eigen::MatrixX2d xy(grid.points.rows(), 2);
  Eigen::VectorXd depth(grid.points.rows());
  for (Eigen::Index p = 0; p < grid.points.rows(); ++p) {
    const Eigen::Vector3d x = grid.points.row(p).transpose();
    xy(p, 0) = right.dot(x), xy(p, 1) = screen_up.dot(x), depth(p) = e.dot(x);
  }
  const Eigen::Vector2d lo = xy.colwise().minCoeff().transpose(), hi = xy.colwise().maxCoeff().transpose();
  const double bar = 110.0, margin = 20.0, top = 40.0;
  const double scale = std::min((view.width_px - bar - 2 * margin) / std::max(hi.x() - lo.x(), 1e-300),
                                (view.height_px - top - margin) / std::max(hi.y() - lo.y(), 1e-300));
  auto px = [&](Eigen::Index p) {
    return Eigen::Vector2d(margin + scale * (xy(p, 0) - lo.x()), top + scale * (hi.y() - xy(p, 1)));
  };
  const Eigen::VectorXd& value = field->values.col(0);
  const double v_min = value.minCoeff(), v_max = value.maxCoeff();
  const double span = v_max > v_min ? v_max - v_min : 1.0;
  std::vector<std::pair<double, const Face*>> order;
  for (const Face& f : faces) {
    double d = 0.0;
    for (int p : f.points) d += depth(p);
    order.emplace_back(d / static_cast<double>(f.points.size()), &f);
  }
  std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(view.width_px) +
                    "\" height=\"" + std::to_string(view.height_px) + "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<text x=\"" + Number(margin, "%.0f") +
         "\" y=\"22\" font-size=\"14\">" + Escaped(title) + "</text>\n";
  for (const auto& [d, f] : order) {
    svg += "<polygon points=\"";
    for (int p : f->points) {
      const Eigen::Vector2d q = px(p);
      svg += Number(q.x(), "%.1f") + "," + Number(q.y(), "%.1f") + " ";
    }
    svg += "\" fill=\"" + Colour((value(f->cell) - v_min) / span) + "\" stroke=\"#333\" stroke-width=\"0.3\"/>\n";
  }
  // The colour bar, MPa.
  const double bx = view.width_px - bar + 20.0, by = top, bh = view.height_px - top - margin - 20.0;
  for (int k = 0; k < 50; ++k)
    svg += "<rect x=\"" + Number(bx, "%.1f") + "\" y=\"" + Number(by + bh * (49 - k) / 50.0, "%.1f") +
           "\" width=\"16\" height=\"" + Number(bh / 50.0 + 0.5, "%.1f") + "\" fill=\"" + Colour(k / 49.0) + "\"/>\n";
  for (int k = 0; k <= 4; ++k)
    svg += "<text x=\"" + Number(bx + 20, "%.1f") + "\" y=\"" + Number(by + bh * (1.0 - k / 4.0) + 4, "%.1f") + "\">" +
           Number(1e-6 * (v_min + span * k / 4.0), "%.3g") + "</text>\n";
  const std::string label = cell_field.size() > 3 && cell_field.ends_with("_Pa")
                                ? cell_field.substr(0, cell_field.size() - 3)
                                : cell_field;
  svg += "<text x=\"" + Number(bx - 40, "%.1f") + "\" y=\"" + Number(by + bh + 18, "%.1f") + "\">" +
         Escaped(label) + " in MPa</text>\n</svg>\n";
  return svg;
}

}  // namespace simchair
