#include "peers/calculix_hex20_tube_mesh.h"

#include <Eigen/Geometry>
#include <cmath>

namespace simchair::calculix_solid {

TubePart AddTube(SolidGeometry& g, const std::vector<TubeStation>& stations, bool closed, double inner_radius_m,
                 double outer_radius_m, int around, int through_wall) {
  const int K = static_cast<int>(stations.size());
  const int I = 2 * around;
  const int J = 2 * through_wall + 1;
  const int along = closed ? K / 2 : (K - 1) / 2;
  std::vector<int> number(static_cast<size_t>(I * J * K), 0);
  const auto index = [&](int i, int j, int k) { return static_cast<size_t>((k * J + j) * I + i); };
  for (int k = 0; k < K; ++k) {
    const TubeStation& s = stations[static_cast<size_t>(k)];
    for (int j = 0; j < J; ++j) {
      const double r = inner_radius_m + (outer_radius_m - inner_radius_m) * j / (J - 1);
      for (int i = 0; i < I; ++i) {
        if ((i % 2) + (j % 2) + (k % 2) > 1) continue;  // not a hex20 node
        const double phi = 2.0 * kPi * i / I;
        number[index(i, j, k)] = g.AddNode(s.centre_m + r * (std::cos(phi) * s.e1 + std::sin(phi) * s.e2));
      }
    }
  }
  // Orientation from the first element's corners 1, 2, 4, 5.
  const auto corner = [&](int xi, int eta, int zeta) {
    return g.p_nodes_m[static_cast<size_t>(number[index(1 + eta, 1 + xi, 1 + zeta)] - 1)];
  };
  const Eigen::Vector3d p1 = corner(-1, -1, -1);
  const bool flip = (corner(1, -1, -1) - p1).dot((corner(-1, 1, -1) - p1).cross(corner(-1, -1, 1) - p1)) < 0.0;

  TubePart part;
  const int sections = closed ? along : along + 1;
  part.section_faces.resize(static_cast<size_t>(sections));
  for (int c = 0; c < along; ++c) {
    for (int b = 0; b < through_wall; ++b) {
      for (int a = 0; a < around; ++a) {
        std::array<int, 20> element{};
        for (size_t n = 0; n < kHex20Nodes.size(); ++n) {
          const auto& [xi, eta, zeta] = kHex20Nodes[n];
          const int j = 2 * b + 1 + xi;
          const int i = (2 * a + 1 + eta) % I;
          const int k = (2 * c + 1 + (flip ? -zeta : zeta)) % K;
          element[n] = number[index(i, j, k)];
        }
        g.elements.push_back(element);
        const int e = static_cast<int>(g.elements.size());
        part.elements.push_back(e);
        // Face 1 is zeta = -1, face 2 zeta = +1.
        part.section_faces[static_cast<size_t>(c)].emplace_back(e, flip ? 2 : 1);
        if (c + 1 < sections) part.section_faces[static_cast<size_t>(c + 1)].emplace_back(e, flip ? 1 : 2);
      }
    }
  }
  // Keep the faces of one side only (the elements before the section, after
  // it at the first section): the section's area weights want one layer.
  for (int c = 0; c < sections; ++c) {
    auto& faces = part.section_faces[static_cast<size_t>(c)];
    const size_t per_slice = static_cast<size_t>(around * through_wall);
    if (faces.size() > per_slice) faces.resize(per_slice);
  }
  part.section_nodes.resize(static_cast<size_t>(sections));
  for (int c = 0; c < sections; ++c) {
    for (int j = 0; j < J; ++j) {
      for (int i = 0; i < I; ++i) {
        const int n = number[index(i, j, 2 * c)];
        if (n > 0) part.section_nodes[static_cast<size_t>(c)].push_back(n);
      }
    }
  }
  return part;
}

std::vector<std::pair<int, double>> SectionWeights(const SolidGeometry& g,
                                                   const std::vector<std::pair<int, int>>& faces) {
  const double gauss_x[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)};
  const double gauss_w[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  std::vector<std::pair<int, double>> weights;
  const auto add = [&](int node, double w) {
    for (auto& [n, v] : weights) {
      if (n == node) {
        v += w;
        return;
      }
    }
    weights.emplace_back(node, w);
  };
  for (const auto& [e, face] : faces) {
    const int zeta = face == 1 ? -1 : 1;
    std::vector<std::array<int, 2>> local;  // (xi, eta) of the face's nodes
    std::vector<int> nodes;
    for (size_t n = 0; n < kHex20Nodes.size(); ++n) {
      if (kHex20Nodes[n][2] != zeta) continue;
      local.push_back({kHex20Nodes[n][0], kHex20Nodes[n][1]});
      nodes.push_back(g.elements[static_cast<size_t>(e - 1)][n]);
    }
    std::vector<double> integral(nodes.size(), 0.0);
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) {
        const double u = gauss_x[a], v = gauss_x[b];
        Eigen::Vector3d dx_du = Eigen::Vector3d::Zero(), dx_dv = Eigen::Vector3d::Zero();
        std::vector<double> N(nodes.size());
        for (size_t k = 0; k < nodes.size(); ++k) {
          const double ui = local[k][0], vi = local[k][1];
          double dNu, dNv;
          if (ui != 0 && vi != 0) {  // corner
            N[k] = 0.25 * (1 + ui * u) * (1 + vi * v) * (ui * u + vi * v - 1);
            dNu = 0.25 * ui * (1 + vi * v) * (2 * ui * u + vi * v);
            dNv = 0.25 * vi * (1 + ui * u) * (ui * u + 2 * vi * v);
          } else if (ui == 0) {      // midside of an edge v = vi
            N[k] = 0.5 * (1 - u * u) * (1 + vi * v);
            dNu = -u * (1 + vi * v);
            dNv = 0.5 * vi * (1 - u * u);
          } else {                   // midside of an edge u = ui
            N[k] = 0.5 * (1 + ui * u) * (1 - v * v);
            dNu = 0.5 * ui * (1 - v * v);
            dNv = -v * (1 + ui * u);
          }
          const Eigen::Vector3d& x = g.p_nodes_m[static_cast<size_t>(nodes[k] - 1)];
          dx_du += dNu * x;
          dx_dv += dNv * x;
        }
        const double dA = dx_du.cross(dx_dv).norm() * gauss_w[a] * gauss_w[b];
        for (size_t k = 0; k < nodes.size(); ++k) integral[k] += N[k] * dA;
      }
    }
    for (size_t k = 0; k < nodes.size(); ++k) add(nodes[k], integral[k]);
  }
  return weights;
}

}  // namespace simchair::calculix_solid
